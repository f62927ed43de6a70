// The job-kind registry (api/jobs/job_kinds.*) is the one list of kinds (the other lists are generated
// from it), and every kind must be wired end to end (schemas, example, run, plots,
// tables).

#include "api/jobs/job_kinds.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "api/outputs/csv_export.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/outputs/plots/plot_catalog.hpp"
#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

std::vector<std::string> registry_names() {
  std::vector<std::string> names;
  for (const JobKind& kind : job_kind_registry()) names.emplace_back(kind.name);
  return names;
}

TEST(JobKindRegistry, NamesAreUniqueAndFound) {
  const std::vector<std::string> names = registry_names();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const std::string& name : names) {
    ASSERT_NE(find_job_kind(name), nullptr) << name;
    EXPECT_EQ(find_job_kind(name)->name, name);
  }
  EXPECT_EQ(find_job_kind("no_such_kind"), nullptr);
  std::vector<std::string> runner;
  for (std::string_view k : job_kinds()) runner.emplace_back(k);
  EXPECT_EQ(runner, names);
}

// The kind enum of schemas/job.schema.json and the fuzz dictionary's kinds are written from the
// registry by scripts/generate-kind-lists; the test kind_lists_are_current fails when they are stale.

TEST(JobKindRegistry, EveryKindHasItsSchemasExampleAndWiring) {
  for (const JobKind& kind : job_kind_registry()) {
    SCOPED_TRACE(std::string(kind.name));
    EXPECT_TRUE(resource(kind.job_schema())) << kind.job_schema();
    EXPECT_TRUE(resource(kind.result_schema())) << kind.result_schema();
    EXPECT_NE(kind.run, nullptr);
    EXPECT_NE(kind.plots, nullptr);
    EXPECT_NE(kind.figure, nullptr);
    EXPECT_NE(kind.tables, nullptr);
    EXPECT_FALSE(kind.title.empty());
    ASSERT_FALSE(kind.examples.empty());
    EXPECT_EQ(kind.examples.front(), kind.name) << "a kind's first example is api/examples/<kind>.json";
    for (std::string_view example : kind.examples) {
      const std::optional<std::string_view> text = resource("api/examples/" + std::string(example) + ".json");
      ASSERT_TRUE(text) << example;
      EXPECT_EQ(json::parse(*text).at("kind"), kind.name) << example;
    }
  }
}

// Every example file belongs to exactly one kind's list (the dashboard offers the registry's).
TEST(JobKindRegistry, EveryExampleFileIsRegistered) {
  std::multiset<std::string> registered;
  for (const JobKind& kind : job_kind_registry()) {
    for (std::string_view example : kind.examples) registered.emplace(example);
  }
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(AERORESP_SOURCE_DIR) + "/api/examples")) {
    if (entry.path().extension() == ".json") files.insert(entry.path().stem().string());
  }
  for (const std::string& file : files) EXPECT_EQ(registered.count(file), 1u) << file;
  EXPECT_EQ(registered.size(), files.size());
}

// Every kind has at least one golden case (tests/regression/cases/*/job.json of that kind).
TEST(JobKindRegistry, EveryKindHasAGoldenCase) {
  std::set<std::string> kinds_with_cases;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(AERORESP_SOURCE_DIR) + "/tests/regression/cases")) {
    std::ifstream in(entry.path() / "job.json");
    if (!in) continue;
    kinds_with_cases.insert(json::parse(in).at("kind").get<std::string>());
  }
  for (const JobKind& kind : job_kind_registry()) {
    EXPECT_EQ(kinds_with_cases.count(std::string(kind.name)), 1u) << kind.name << " has no golden case";
  }
}

// A kind's example runs, and its result reaches that kind's plots and tables through the
// registry (the catalog functions dispatch on the result's kind).
TEST(JobKindRegistry, ResultsDispatchToTheirKindsPlotsAndTables) {
  const JobKind* kind = find_job_kind("growth_functions");
  ASSERT_NE(kind, nullptr);
  const std::optional<std::string_view> text = resource("api/examples/growth_functions.json");
  ASSERT_TRUE(text);
  const json job = json::parse(*text);
  const json result = run_job(job);
  ASSERT_EQ(result.at("kind"), "growth_functions");
  const auto plots = plots::plots_for(job, result);
  ASSERT_FALSE(plots.empty());
  EXPECT_EQ(plots.size(), kind->plots(result).size());
  EXPECT_TRUE(plots::render_plot(job, result, plots.front().name));
  const std::vector<std::string> tables = csv_tables(result);
  ASSERT_FALSE(tables.empty());
  EXPECT_EQ(tables.front(), kind->tables(result).front().name);
  EXPECT_TRUE(render_csv(result, tables.front()));
  json other = result;
  other["kind"] = "no_such_kind";
  EXPECT_TRUE(plots::plots_for(job, other).empty());
  EXPECT_TRUE(csv_tables(other).empty());
}

}  // namespace
// The layers: the core has no JSON and no api, and neither do its tests (they take the
// catalog from tests/support/). Scans the files, so a new include is caught at once.
TEST(TreeLayout, TheCoreAndItsTestsIncludeNoApiHeader) {
  std::vector<std::string> offenders;
  for (const char* dir : {"core", "tests/core"}) {
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(std::string(AERORESP_SOURCE_DIR) + "/" + dir)) {
      const auto ext = entry.path().extension();
      if (ext != ".cpp" && ext != ".hpp") continue;
      std::ifstream in(entry.path());
      std::string line;
      while (std::getline(in, line)) {
        if (line.rfind("#include \"api/", 0) == 0) offenders.push_back(entry.path().string() + ": " + line);
      }
    }
  }
  EXPECT_TRUE(offenders.empty()) << offenders.size() << " include(s), e.g. " << (offenders.empty() ? "" : offenders[0]);
}

}  // namespace aeroresp::api
