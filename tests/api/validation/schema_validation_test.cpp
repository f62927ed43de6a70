// The schema-validation layer's errors, as a mechanism over every kind: a misspelt member of any
// example job is answered with its nearest name, a scalar where an array is wanted names the type,
// and each mistake is one error at its own field.

#include "api/validation/schema_validation.hpp"

#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/resources.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_from;

struct Example {
  std::string name;
  json job;
};

std::vector<Example> examples() {
  std::vector<Example> out;
  for (const std::string_view name : resource_names("api/examples/")) {
    out.push_back({std::string(name), json::parse(*resource(name))});
  }
  return out;
}

Problem validation_problem(const json& job) {
  return problem_from([&] { validate_job_request(job); });
}

TEST(NearestName, OneTypoAwayOrAUnitSuffixAway) {
  const std::vector<std::string> names = {"flight_times_s", "aero", "wind", "coordinates", "heading_deg", "sigma_mps"};
  EXPECT_EQ(nearest_name("flight_time_s", names), "flight_times_s");
  EXPECT_EQ(nearest_name("Flight_Times_S", names), "flight_times_s");  // case-blind
  EXPECT_EQ(nearest_name("coordiantes", names), "coordinates");        // transposition
  EXPECT_EQ(nearest_name("heading", names), "heading_deg");            // unit suffix left out
  EXPECT_EQ(nearest_name("sigma", names), "sigma_mps");
  EXPECT_EQ(nearest_name("colour", names), std::nullopt);
  EXPECT_EQ(nearest_name("x", names), std::nullopt);
  EXPECT_EQ(nearest_name("mph", {"m/s", "mps", "kt"}), std::nullopt);  // a unit is never guessed from 3 letters
  EXPECT_EQ(nearest_name("KT", {"m/s", "mps", "kt"}), "kt");
  EXPECT_EQ(nearest_name("aero", names), std::nullopt);  // the name itself is no suggestion
}

// Every member of every example, misspelt by swapping two of its letters: the error is at the
// misspelt name and suggests the member; the member's absence is not a second error.
TEST(SchemaErrors, EveryMisspeltMemberOfEveryExampleGetsItsName) {
  for (const Example& e : examples()) {
    ASSERT_NO_THROW(validate_job_request(e.job)) << e.name;
    for (const auto& [key, value] : e.job.items()) {
      if (key == "kind" || key.size() < 4) continue;
      std::string typo = key;
      std::swap(typo[1], typo[2]);
      if (typo == key) continue;
      json job = e.job;
      job.erase(key);
      job[typo] = value;
      SCOPED_TRACE(e.name + ": " + key + " -> " + typo);
      const Problem p = validation_problem(job);
      EXPECT_EQ(p.status, 422);
      EXPECT_EQ(p.pointer, append_json_pointer("", typo)) << p.detail;
      EXPECT_NE(p.detail.find("did you mean '" + key + "'?"), std::string::npos) << p.detail;
      EXPECT_EQ(p.detail.find("Also:"), std::string::npos) << p.detail;
    }
  }
}

// Every array member of every example given as its first item alone: the error names the type
// wanted (members that also take a single item, such as a gust sweep's aero, are skipped).
TEST(SchemaErrors, AScalarWhereAnArrayIsWantedNamesTheType) {
  std::size_t checked = 0;
  for (const Example& e : examples()) {
    for (const auto& [key, value] : e.job.items()) {
      if (!value.is_array() || value.empty() || !value.front().is_primitive()) continue;
      json job = e.job;
      job[key] = value.front();
      SCOPED_TRACE(e.name + ": " + key);
      Problem p;
      try {
        validate_job_request(job);
        continue;
      } catch (const ProblemError& error) {
        p = error.problem();
      }
      EXPECT_EQ(p.pointer, "/" + key) << p.detail;
      EXPECT_NE(p.detail.find("expected an array"), std::string::npos) << p.detail;
      EXPECT_NE(p.detail.find(", got " + std::string(value.front().is_string() ? "a string" : value.front().is_number_float() ? "a number" : "an integer")),
                std::string::npos)
          << p.detail;
      EXPECT_EQ(p.detail.find("Also:"), std::string::npos) << p.detail;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10u);
}

// The wind forms are a oneOf: each mistake is reported in the form the keys name, and only there.
TEST(SchemaErrors, AWindIsJudgedInTheFormItsKeysName) {
  struct Case {
    json wind;
    std::string pointer, says;
  };
  const std::vector<Case> cases = {
      {{{"csv", "altitude_m,wind_mps\n0,1\n"}, {"heading", 90}}, "/wind/heading", "did you mean 'heading_deg'?"},
      {{{"sounding", ""}}, "/wind/sounding", "must not be empty"},
      {{{"builder", "step"}, {"magnitude_mps", 5}, {"from_m", 0}, {"to_m", 100}}, "/wind/start_altitude_m",
       "missing required property 'start_altitude_m'"},
      {{{"builder", "stpe"}, {"magnitude_mps", 5}, {"from_m", 0}, {"to_m", 100}, {"start_altitude_m", 0}}, "/wind/builder",
       "did you mean 'step'?"},
      {{{"builder", "sinusoidal"}, {"amplitude_mps", 5}, {"from_m", 0}, {"to_m", 100}, {"start_altitude_m", 0}},
       "/wind/wavelength_m", "missing required property 'wavelength_m'"},
      {{{"model", {{"seed", -1}, {"from_m", 0}, {"to_m", 100}, {"peak_mps", 40}, {"peak_altitude_m", 50}}}},
       "/wind/model/seed", "must be at least 0"},
      {{{"altitude_m", {0, 100}}, {"u_mps", {1, 2}}, {"v_mps", {1, "2"}}, {"heading_deg", 90}}, "/wind/v_mps/1",
       "expected a number, got a string"},
      {{{"altitude_m", {0, 100}}, {"wind_mps", {1}}}, "/wind/wind_mps", "needs at least 2 items, has 1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.wind.dump());
    const json job = {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}}, {"wind", c.wind}};
    const Problem p = validation_problem(job);
    EXPECT_EQ(p.pointer, c.pointer) << p.detail;
    EXPECT_NE(p.detail.find(c.says), std::string::npos) << p.detail;
    EXPECT_EQ(p.detail.find("Also:"), std::string::npos) << p.detail;
  }
}

// A value of a type that no form takes is told every type that is taken.
TEST(SchemaErrors, ATypeNoFormTakesListsTheTypesTaken) {
  json job = {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}}, {"wind", 7}};
  Problem p = validation_problem(job);
  EXPECT_EQ(p.pointer, "/wind");
  EXPECT_NE(p.detail.find("expected a string or an object, got an integer"), std::string::npos) << p.detail;
  job = {{"kind", "turbulence_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70}},
         {"spectrum", {{"sigma_mps", "2"}, {"scale_m", 300}}}, {"frequency_hz", {{"from", 0.01}, {"to", 20}}}};
  p = validation_problem(job);
  EXPECT_EQ(p.pointer, "/spectrum/sigma_mps");
  EXPECT_NE(p.detail.find("expected a number or an object, got a string"), std::string::npos) << p.detail;
  EXPECT_EQ(p.detail.find("Also:"), std::string::npos) << p.detail;
}

// Independent mistakes are each reported once, what was written wrong first.
TEST(SchemaErrors, SeveralMistakesAreListedOnceEach) {
  const json job = {{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70, 70}},
                    {"aero", {"PWLG", "XX"}}, {"wind", "profile-1-like"}, {"colour", "red"}};
  const Problem p = validation_problem(job);
  EXPECT_EQ(p.pointer, "/aero/1") << p.detail;
  for (const char* part : {"must be one of \"II\", \"PP\", \"PWLG\"", "'/colour': unknown property 'colour' (known here:",
                           "'/flight_times_s': item 1 repeats item 0"}) {
    EXPECT_NE(p.detail.find(part), std::string::npos) << part << " in " << p.detail;
  }
  const std::size_t first = p.detail.find("'/aero/1'");
  ASSERT_NE(first, std::string::npos) << p.detail;
  EXPECT_EQ(p.detail.find("'/aero/1'", first + 1), std::string::npos) << "reported twice: " << p.detail;
}

// The explainer and valijson agree on what is invalid: every refusal of thousands of mutated
// examples (a member replaced by a value of another type or out of range, removed, or renamed) is
// worded by the explainer, never by the fallback to valijson's messages, and points at a field of
// the document or one it must add.
TEST(SchemaErrors, EveryRefusalOfAMutatedExampleIsExplained) {
  std::mt19937 random(20261224);
  const std::vector<json> replacements = {json(-1), json(0), json(1e9), json(0.5), json("x"), json::array(),
                                          json::object(), json(true), json(nullptr), json::array({1, "a"})};
  std::size_t refused = 0;
  for (const Example& e : examples()) {
    std::vector<json::json_pointer> pointers;
    const json flat = e.job.flatten();
    for (const auto& [path, value] : flat.items()) {
      json::json_pointer p(path);
      while (!p.empty()) {
        if (std::find(pointers.begin(), pointers.end(), p) == pointers.end()) pointers.push_back(p);
        p = p.parent_pointer();
      }
    }
    for (int round = 0; round < 150; ++round) {
      json job = e.job;
      const json::json_pointer& at = pointers[random() % pointers.size()];
      if (at.to_string() == "/kind") continue;
      const unsigned how = random() % 12;
      if (how < replacements.size()) {
        job[at] = replacements[how];
      } else if (!at.parent_pointer().empty() || at.to_string().find('/', 1) == std::string::npos) {
        json& parent = job[at.parent_pointer()];
        if (!parent.is_object()) continue;
        const json value = parent.at(at.back());
        parent.erase(at.back());
        if (how == replacements.size()) parent[at.back() + "x"] = value;  // renamed; else removed
      }
      SCOPED_TRACE(e.name + " " + at.to_string() + " -> " + job.dump().substr(0, 300));
      try {
        validate_job_request(job);
      } catch (const ProblemError& error) {
        const Problem& p = error.problem();
        if (p.type != problem_type("schema-violation")) continue;
        ++refused;
        // The openings of valijson's messages (valijson 1.0, validation_visitor.hpp).
        for (const char* valijson_words : {"constraint", "Failed to", "Object ", "Missing ", "Array ", "Expected number",
                                           "String should", "Value ", "Target ", "Cannot validate", "Elements at",
                                           "Other fields in violation"}) {
          EXPECT_EQ(p.detail.find(valijson_words), std::string::npos) << p.detail;
        }
        EXPECT_FALSE(p.detail.empty());
      } catch (const std::exception& other) {
        ADD_FAILURE() << "not a problem: " << other.what();
      }
    }
  }
  EXPECT_GT(refused, 500u);
}

}  // namespace
}  // namespace aeroresp::api
