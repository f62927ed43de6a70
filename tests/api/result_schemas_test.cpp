// Every example job's result validates against schemas/<kind>.result.schema.json, every job kind
// has both schemas, and the result schemas do reject a wrong result (so the check can fail).

#include <string>

#include <gtest/gtest.h>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/resources.hpp"
#include "api/validation/schema_validation.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

std::string result_schema(const std::string& kind) { return "schemas/" + kind + ".result.schema.json"; }

TEST(ResultSchemas, EveryKindHasJobAndResultSchemas) {
  for (const std::string_view kind : job_kinds()) {
    EXPECT_TRUE(resource("schemas/" + std::string(kind) + ".job.schema.json")) << kind;
    EXPECT_TRUE(resource(result_schema(std::string(kind)))) << kind;
  }
}

TEST(ResultSchemas, EveryKindHasAnExample) {
  for (const std::string_view kind : job_kinds()) {
    bool found = false;
    for (const std::string_view name : resource_names("api/examples/")) {
      const json job = json::parse(*resource(name));
      found = found || job.value("kind", "") == kind;
    }
    EXPECT_TRUE(found) << "no api/examples/*.json of kind " << kind;
  }
}

TEST(ResultSchemas, EveryExampleResultValidates) {
  int checked = 0;
  for (const std::string_view name : resource_names("api/examples/")) {
    const json job = json::parse(*resource(name));
    const std::string kind = job.at("kind");
    json result;
    ASSERT_NO_THROW(result = run_job(job)) << name;
    try {
      validate_against_schema(result, result_schema(kind));
    } catch (const ProblemError& e) {
      ADD_FAILURE() << name << ": " << e.problem().detail << " at " << e.problem().pointer;
    }
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(ResultSchemas, EveryResultCarriesWarningsAndItsSchemaRequiresThem) {
  // Every kind's result has warnings [{code, pointer, detail}] (empty for the examples, whose
  // vehicle is the catalog's), and a result without them does not validate.
  for (const std::string_view name : resource_names("api/examples/")) {
    const json job = json::parse(*resource(name));
    const json result = run_job(job);
    ASSERT_TRUE(result.contains("warnings")) << name;
    EXPECT_TRUE(result.at("warnings").is_array()) << name;
    for (const json& w : result.at("warnings")) {
      EXPECT_TRUE(w.at("code").is_string() && w.at("pointer").is_string() && w.at("detail").is_string()) << name << w;
    }
    json without = result;
    without.erase("warnings");
    EXPECT_THROW(validate_against_schema(without, result_schema(job.at("kind"))), ProblemError) << name;
  }
}

TEST(ResultSchemas, AWrongResultIsRejected) {
  const json job = json::parse(*resource("api/examples/growth_functions.json"));
  json result = run_job(job);
  json wrong_kind = result;
  wrong_kind["kind"] = "impulse_response";
  EXPECT_THROW(validate_against_schema(wrong_kind, result_schema("growth_functions")), ProblemError);
  json no_cache = result;
  no_cache.erase("cache");
  EXPECT_THROW(validate_against_schema(no_cache, result_schema("growth_functions")), ProblemError);
  json text_series = result;
  text_series["series"]["PP"]["N"][0] = "1.0";
  EXPECT_THROW(validate_against_schema(text_series, result_schema("growth_functions")), ProblemError);
}

}  // namespace
}  // namespace aeroresp::api
