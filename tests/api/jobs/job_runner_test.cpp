#include "api/jobs/job_runner.hpp"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "tests/api/problem_testing.hpp"
#include "api/validation/schema_validation.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

const json kGoodGrowthFunctionsJob = {
    {"kind", "growth_functions"}, {"vehicle", "saturn-c5-like"}, {"flight_time_s", 70},
    {"aero", {"PWLG", "PP", "II"}}, {"input", "step"},          {"t_end_s", 0.5},
    {"dt_s", 0.0005}};

json good_job_with(const std::string& key, const json& value) {
  json job = kGoodGrowthFunctionsJob;
  job[key] = value;
  return job;
}

json good_job_without(const std::string& key) {
  json job = kGoodGrowthFunctionsJob;
  job.erase(key);
  return job;
}

using testing::problem_from;

void expect_problem(const Problem& p, int status, const std::string& slug,
                    const std::string& pointer) {
  EXPECT_EQ(p.status, status) << p.to_json().dump();
  EXPECT_EQ(p.type, "https://aeroresp.dev/problems/" + slug) << p.to_json().dump();
  EXPECT_EQ(p.pointer, pointer) << p.to_json().dump();
  EXPECT_FALSE(p.title.empty());
  EXPECT_FALSE(p.detail.empty());
}

void expect_job_problem(const json& job, int status, const std::string& slug,
                        const std::string& pointer) {
  SCOPED_TRACE(job.dump());
  expect_problem(problem_from([&] { run_job(job); }), status, slug, pointer);
}

// ---- Problem ----------------------------------------------------------------------------------

TEST(Problem, ToJsonHasRfc9457Members) {
  const Problem p{422, problem_type("invalid-value"), "Invalid value", "dt_s must be > 0", "/dt_s"};
  const json j = p.to_json();
  EXPECT_EQ(j.at("type"), "https://aeroresp.dev/problems/invalid-value");
  EXPECT_EQ(j.at("title"), "Invalid value");
  EXPECT_EQ(j.at("status"), 422);
  EXPECT_EQ(j.at("detail"), "dt_s must be > 0");
  EXPECT_EQ(j.at("pointer"), "/dt_s");
}

TEST(Problem, ToJsonOmitsEmptyPointer) {
  const Problem p{500, problem_type("internal"), "Internal error", "boom", ""};
  EXPECT_FALSE(p.to_json().contains("pointer"));
}

TEST(Problem, ThrowProblemCarriesEverything) {
  const Problem p = problem_from(
      [] { throw_problem("unknown-vehicle", "no 'x'", "/vehicle"); });
  expect_problem(p, 404, "unknown-vehicle", "/vehicle");
  EXPECT_EQ(p.detail, "no 'x'");
  try {
    throw_problem("unknown-vehicle", "no 'x'", "/vehicle");
  } catch (const std::runtime_error& e) {  // usable as a plain exception too
    EXPECT_NE(std::string(e.what()).find("no 'x'"), std::string::npos);
  }
}

TEST(Problem, JsonPointerEscaping) {
  EXPECT_EQ(append_json_pointer("", "dt_s"), "/dt_s");
  EXPECT_EQ(append_json_pointer("/aero", "1"), "/aero/1");
  EXPECT_EQ(append_json_pointer("", "a/b~c"), "/a~1b~0c");
  EXPECT_EQ(append_json_pointer("", ""), "/");
}

TEST(SchemaValidation, PointerFromValijsonContext) {
  EXPECT_EQ(json_pointer_from_validation_context({"<root>"}), "");
  EXPECT_EQ(json_pointer_from_validation_context({"<root>", "[dt_s]"}), "/dt_s");
  EXPECT_EQ(json_pointer_from_validation_context({"<root>", "[aero]", "[1]"}), "/aero/1");
  EXPECT_EQ(json_pointer_from_validation_context({"[0]"}), "/0");
  EXPECT_EQ(json_pointer_from_validation_context({"<root>", "[a/b]", "[~x]"}), "/a~1b/~0x");
}

// ---- parse_job_text ---------------------------------------------------------------------------

TEST(ParseJobText, ParsesValidJson) {
  EXPECT_EQ(parse_job_text(R"({"kind":"growth_functions"})").at("kind"), "growth_functions");
}

TEST(ParseJobText, MalformedJsonIs400WithBytePosition) {
  const Problem p = problem_from([] { parse_job_text(R"({"kind": "growth_functions",})"); });
  expect_problem(p, 400, "malformed-json", "");
  EXPECT_NE(p.detail.find("byte 29"), std::string::npos) << p.detail;
}

// Found by the job fuzzer: nlohmann reports 1e999 as out_of_range, which escaped as a 500.
TEST(ParseJobText, NumberBeyondADoubleIs400) {
  expect_problem(problem_from([] { parse_job_text(R"({"kind":"growth_functions","t_end_s":1e999})"); }), 400,
                 "malformed-json", "");
}

TEST(ParseJobText, EmptyAndTruncatedTextAreMalformed) {
  expect_problem(problem_from([] { parse_job_text(""); }), 400, "malformed-json", "");
  expect_problem(problem_from([] { parse_job_text("{\"kind\": "); }), 400, "malformed-json", "");
  expect_problem(problem_from([] { parse_job_text("{} trailing"); }), 400, "malformed-json", "");
}

// ---- envelope -------------------------------------------------------------------------------

TEST(RunJob, MissingKind) {
  expect_job_problem(json::object(), 422, "schema-violation", "/kind");
  expect_job_problem(json{{"vehicle", "saturn-c5-like"}}, 422, "schema-violation", "/kind");
}

TEST(RunJob, MissingKindDetailNamesTheRule) {
  const Problem p = problem_from([] { run_job(json::object()); });
  EXPECT_NE(p.detail.find("missing required property 'kind'"), std::string::npos) << p.detail;
}

TEST(RunJob, KindMustBeAString) {
  expect_job_problem(json{{"kind", 7}}, 422, "schema-violation", "/kind");
  expect_job_problem(json{{"kind", ""}}, 422, "schema-violation", "/kind");
}

TEST(RunJob, JobMustBeAnObject) {
  expect_job_problem(json::array({1, 2}), 422, "schema-violation", "");
  expect_job_problem(json("growth_functions"), 422, "schema-violation", "");
}

TEST(RunJob, UnknownKindListsKnownKinds) {
  const Problem p = problem_from([] { run_job(json{{"kind", "teleport"}}); });
  expect_problem(p, 422, "unknown-kind", "/kind");
  EXPECT_NE(p.detail.find("teleport"), std::string::npos) << p.detail;
  for (const std::string_view kind : job_kinds()) {
    EXPECT_NE(p.detail.find(kind), std::string::npos) << p.detail;
  }
}

TEST(RunJob, KnowsGrowthFunctions) {
  const std::vector<std::string_view> kinds = job_kinds();
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "growth_functions"), kinds.end());
}

// ---- growth_functions schema ------------------------------------------------------------------

TEST(GrowthFunctionsSchema, AcceptsTheGoodJob) {
  EXPECT_NO_THROW(
      validate_against_schema(kGoodGrowthFunctionsJob, "schemas/growth_functions.job.schema.json"));
  json minimal = good_job_without("aero");
  minimal["method"] = "quadrature";
  minimal["output_every"] = 10;
  minimal["vehicle"] = json{{"name", "inline"}};  // the vehicle parser checks the object
  EXPECT_NO_THROW(validate_against_schema(minimal, "schemas/growth_functions.job.schema.json"));
}

TEST(GrowthFunctionsSchema, NonPositiveTimeStep) {
  expect_job_problem(good_job_with("dt_s", 0), 422, "schema-violation", "/dt_s");
  expect_job_problem(good_job_with("dt_s", -0.001), 422, "schema-violation", "/dt_s");
  expect_job_problem(good_job_with("dt_s", "0.001"), 422, "schema-violation", "/dt_s");
}

TEST(GrowthFunctionsSchema, DetailNamesFieldAndRule) {
  const Problem p = problem_from([] { run_job(good_job_with("dt_s", -1)); });
  EXPECT_NE(p.detail.find("/dt_s"), std::string::npos) << p.detail;
  EXPECT_NE(p.detail.find("greater than"), std::string::npos) << p.detail;
}

TEST(GrowthFunctionsSchema, UnknownRepresentationPointsAtTheItem) {
  expect_job_problem(good_job_with("aero", {"PP", "XX"}), 422, "schema-violation", "/aero/1");
  const Problem p = problem_from([] { run_job(good_job_with("aero", {"PP", "XX"})); });
  EXPECT_NE(p.detail.find("\"XX\""), std::string::npos) << p.detail;
  EXPECT_NE(p.detail.find("must be one of \"II\", \"PP\", \"PWLG\""), std::string::npos) << p.detail;
}

TEST(GrowthFunctionsSchema, RepresentationList) {
  expect_job_problem(good_job_with("aero", json::array()), 422, "schema-violation", "/aero");
  expect_job_problem(good_job_with("aero", {"PP", "PP"}), 422, "schema-violation", "/aero");
  expect_job_problem(good_job_with("aero", "PP"), 422, "schema-violation", "/aero");
}

TEST(GrowthFunctionsSchema, WrongInput) {
  expect_job_problem(good_job_with("input", "ramp"), 422, "schema-violation", "/input");
  expect_job_problem(good_job_with("input", 1), 422, "schema-violation", "/input");
}

TEST(GrowthFunctionsSchema, ExtraPropertyPointsAtIt) {
  expect_job_problem(good_job_with("colour", "red"), 422, "schema-violation", "/colour");
  const Problem p = problem_from([] { run_job(good_job_with("colour", "red")); });
  EXPECT_NE(p.detail.find("colour"), std::string::npos) << p.detail;
  // The pointer escapes the name (RFC 6901).
  expect_job_problem(good_job_with("a/b", 1), 422, "schema-violation", "/a~1b");
}

TEST(GrowthFunctionsSchema, MissingRequiredField) {
  for (const char* field : {"vehicle", "flight_time_s", "input", "t_end_s", "dt_s"}) {
    expect_job_problem(good_job_without(field), 422, "schema-violation", std::string("/") + field);
  }
}

TEST(GrowthFunctionsSchema, RecordLength) {
  expect_job_problem(good_job_with("t_end_s", 0), 422, "schema-violation", "/t_end_s");
  expect_job_problem(good_job_with("t_end_s", 60.5), 422, "schema-violation", "/t_end_s");
  EXPECT_NO_THROW(validate_against_schema(good_job_with("t_end_s", 60),
                                          "schemas/growth_functions.job.schema.json"));
}

TEST(GrowthFunctionsSchema, OptionalFields) {
  expect_job_problem(good_job_with("method", "euler"), 422, "schema-violation", "/method");
  expect_job_problem(good_job_with("output_every", 0), 422, "schema-violation", "/output_every");
  expect_job_problem(good_job_with("output_every", 1.5), 422, "schema-violation", "/output_every");
}

TEST(GrowthFunctionsSchema, VehicleAndBandTypes) {
  expect_job_problem(good_job_with("vehicle", 5), 422, "schema-violation", "/vehicle");
  expect_job_problem(good_job_with("vehicle", ""), 422, "schema-violation", "/vehicle");
  expect_job_problem(good_job_with("flight_time_s", "70"), 422, "schema-violation",
                     "/flight_time_s");
}

TEST(GrowthFunctionsSchema, OtherViolationsAreListedInTheDetail) {
  json job = good_job_with("aero", {"PP", "XX"});
  job["dt_s"] = 0;
  job.erase("input");
  const Problem p = problem_from([&] { run_job(job); });
  expect_problem(p, 422, "schema-violation", "/aero/1");  // the deepest field wins
  EXPECT_NE(p.detail.find("'/dt_s'"), std::string::npos) << p.detail;
  EXPECT_NE(p.detail.find("'/input'"), std::string::npos) << p.detail;
  EXPECT_EQ(p.detail.find("'/aero'"), std::string::npos) << p.detail;  // only a summary of /aero/1
}

TEST(SchemaValidation, UnknownSchemaIsInternal) {
  expect_problem(problem_from([] { validate_against_schema(json::object(), "schemas/nope.json"); }),
                 500, "internal", "");
}

TEST(SchemaValidation, SafeFromSeveralThreads) {
  // First use of each schema happens concurrently: the cache must parse it once, safely.
  std::atomic<int> wrong{0};
  std::vector<std::thread> workers;
  for (int t = 0; t < 8; ++t) {
    workers.emplace_back([&wrong, t] {
      for (int i = 0; i < 50; ++i) {
        try {
          validate_against_schema(good_job_with("dt_s", (t + i) % 2 == 0 ? 0.001 : -1.0),
                                  "schemas/growth_functions.job.schema.json");
          if ((t + i) % 2 != 0) ++wrong;
        } catch (const ProblemError& e) {
          if ((t + i) % 2 == 0 || e.problem().pointer != "/dt_s") ++wrong;
        }
      }
    });
  }
  for (std::thread& w : workers) w.join();
  EXPECT_EQ(wrong.load(), 0);
}

// ---- handler exceptions ----------------------------------------------------------------------

json throws_out_of_range(const json&, JobContext&) { throw std::out_of_range("spline abscissa 3.5 beyond 3"); }
json throws_problem(const json&, JobContext&) {
  throw_problem("invalid-value", "dt_s too large", "/dt_s");
}
json throws_int(const json&, JobContext&) { throw 42; }
json echoes(const json& job, JobContext&) { return job; }
json reports_half_done(const json& job, JobContext& context) {
  context.progress(0.5);
  return job;
}

json run_handler_alone(JobHandler handler, const json& job) {
  JobContext context;
  return run_handler(handler, job, context);
}

TEST(RunHandler, OtherExceptionsBecomeInternalWithAReferenceNotTheLibrarysText) {
  ::testing::internal::CaptureStderr();
  const Problem p = problem_from([] { run_handler_alone(&throws_out_of_range, json::object()); });
  const std::string log = ::testing::internal::GetCapturedStderr();
  expect_problem(p, 500, "internal", "");
  EXPECT_EQ(p.detail.find("spline abscissa"), std::string::npos) << p.detail;  // the field, not the core's words
  const std::string reference = internal_error_reference("spline abscissa 3.5 beyond 3");
  EXPECT_NE(p.detail.find(reference), std::string::npos) << p.detail;
  // The message is in the log, under the same reference.
  EXPECT_NE(log.find(reference + ": spline abscissa 3.5 beyond 3"), std::string::npos) << log;
  expect_problem(problem_from([] { run_handler_alone(&throws_int, json::object()); }), 500, "internal",
                 "");
}

TEST(RunHandler, ProblemsPassThrough) {
  expect_problem(problem_from([] { run_handler_alone(&throws_problem, json::object()); }), 422,
                 "invalid-value", "/dt_s");
  EXPECT_EQ(run_handler_alone(&echoes, json{{"a", 1}}), (json{{"a", 1}}));
}

TEST(RunHandler, CancellationFromTheProgressSinkPassesThrough) {
  std::vector<double> reported;
  JobContext context([&](double f) { reported.push_back(f); return false; }, nullptr);
  EXPECT_THROW(run_handler(&reports_half_done, json::object(), context), JobCancelled);
  EXPECT_EQ(reported, std::vector<double>{0.5});
}

TEST(RunJob, ResultSaysHowItUsedTheCache) {
  const json result = run_job(kGoodGrowthFunctionsJob);
  ASSERT_TRUE(result.contains("cache")) << result.dump().substr(0, 200);
  EXPECT_GE(result.at("cache").at("hits").get<int>(), 0);
  // No cache attached: whatever the job looked up was a miss.
  EXPECT_EQ(result.at("cache").at("hits").get<int>(), 0);
}

// ---- the handler (api/jobs/growth_functions/growth_functions_job.cpp and the vehicle catalog) --

TEST(RunJob, GoodGrowthFunctionsJobRuns) {
  json result;
  ASSERT_NO_THROW(result = run_job(kGoodGrowthFunctionsJob));
  EXPECT_TRUE(result.is_object()) << result.dump().substr(0, 200);
  EXPECT_FALSE(result.empty());
}

TEST(RunJob, UnknownVehicle) {
  expect_job_problem(good_job_with("vehicle", "saturn-c9-imaginary"), 404, "unknown-vehicle",
                     "/vehicle");
}

TEST(RunJob, UnknownBand) {
  expect_job_problem(good_job_with("flight_time_s", 1000), 422, "unknown-band", "/flight_time_s");
}

}  // namespace
}  // namespace aeroresp::api

namespace aeroresp::api {
namespace {

// A result is checked where it is built (the worker, the CLI): a non-finite number is a problem
// naming the member, never a silent null; a text beyond --max-result-mb is refused, never stored.
TEST(CheckedResultText, NonFiniteNumbersAreAProblemNamingTheMember) {
  const nlohmann::json finite = {{"rows", {{{"max_response", 0.5}}}}};
  EXPECT_EQ(checked_result_text(finite, 0.0), finite.dump());
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    nlohmann::json result = finite;
    result["rows"][0]["max_response"] = bad;
    const Problem p = testing::problem_from([&] { checked_result_text(result, 0.0); });
    EXPECT_EQ(p.status, 422);
    EXPECT_EQ(p.type, problem_type("non-finite-result"));
    EXPECT_NE(p.detail.find("/rows/0/max_response"), std::string::npos) << p.detail;
  }
}

TEST(CheckedResultText, ATextBeyondTheLimitIsRefused) {
  const nlohmann::json result = {{"values", std::vector<double>(1000, 0.125)}};
  const std::string text = result.dump();
  EXPECT_EQ(checked_result_text(result, static_cast<double>(text.size())), text);
  const Problem p = testing::problem_from([&] { checked_result_text(result, static_cast<double>(text.size()) - 1.0); });
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.type, problem_type("result-too-large"));
  EXPECT_NE(p.detail.find("--max-result-mb"), std::string::npos);
}

}  // namespace
}  // namespace aeroresp::api
