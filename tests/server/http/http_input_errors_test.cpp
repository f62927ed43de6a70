// Mistakes in a job as a user makes them, through the real server on loopback: each gets one
// problem at the field that is wrong, saying what was expected (tests/support/input_error_cases.hpp);
// units are never assumed, and the spellings people write are understood.

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/http/http_fixture.hpp"
#include "tests/support/input_error_cases.hpp"

namespace aeroresp::server {
namespace {

class HttpInputErrorsTest : public HttpServiceTest {};

TEST_F(HttpInputErrorsTest, EveryMistakeGetsOneErrorAtTheWrongField) {
  start(0);
  for (const auto& c : testing::input_error_cases()) {
    SCOPED_TRACE(c.name);
    const httplib::Result res = post_job(c.job.dump());
    expect_problem(res, 422);
    if (!res) continue;
    const json problem = json::parse(res->body);
    EXPECT_EQ(problem.value("type", ""), "https://aeroresp.dev/problems/schema-violation") << res->body;
    EXPECT_EQ(problem.value("pointer", ""), c.pointer) << res->body;
    const std::string detail = problem.value("detail", "");
    for (const std::string& words : c.says) EXPECT_NE(detail.find(words), std::string::npos) << words << " in " << detail;
    for (const std::string& words : c.not_says) EXPECT_EQ(detail.find(words), std::string::npos) << words << " in " << detail;
    EXPECT_EQ(detail.find("Also:"), std::string::npos) << "more than one error: " << detail;
  }
  // The server kept serving.
  const httplib::Result health = client_->Get("/v1/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
}

// Two mistakes, each said with what to do: the value given is reported first, then the member
// the job lacks (by name, with what it takes), and nothing else.
TEST_F(HttpInputErrorsTest, AWrongValueComesFirstAndAMissingMemberSaysWhatItTakes) {
  start(0);
  const json job = {{"kind", "turbulence_response"},
                    {"vehicle", "saturn-c5-like"},
                    {"flight_times_s", {70}},
                    {"spectrum", {{"sigma_mps", -1.0}, {"scale_m", 300}}}};
  const httplib::Result res = post_job(job.dump());
  expect_problem(res, 422);
  ASSERT_TRUE(res);
  const json problem = json::parse(res->body);
  EXPECT_EQ(problem.value("pointer", ""), "/spectrum/sigma_mps") << res->body;
  const std::string detail = problem.value("detail", "");
  EXPECT_NE(detail.find("must be at least"), std::string::npos) << detail;
  EXPECT_NE(detail.find("'/frequency_hz': missing required property 'frequency_hz': an object"), std::string::npos)
      << detail;
  EXPECT_EQ(detail.find("/spectrum/scale_m"), std::string::npos) << detail;
}

std::vector<double> eta1_of(const json& result) {
  return result.at("bands").at(0).at("responses").at("PWLG").at("eta1").get<std::vector<double>>();
}

// "feet" and "knots" as written are the units they name: the response equals that of the same
// profile converted by hand to metres and m/s (1 ft = 0.3048 m, 1 kt = 1852/3600 m/s).
TEST_F(HttpInputErrorsTest, UnitsAsPeopleWriteThemAreTheUnitsTheyName) {
  start(1);
  json spelt = testing::feet_and_knots_profile();
  spelt["altitude_unit"] = "feet";
  spelt["speed_unit"] = "knots";
  json si = {{"altitude_m", json::array()}, {"wind_mps", json::array()}};
  for (const json& ft : spelt.at("altitude")) si["altitude_m"].push_back(ft.get<double>() * 0.3048);
  for (const json& kt : spelt.at("wind")) si["wind_mps"].push_back(kt.get<double>() * 1852.0 / 3600.0);

  const auto run = [&](const json& wind) {
    const httplib::Result res = post_job(testing::wind_job_with(wind).dump(), "?wait=30");
    EXPECT_TRUE(res);
    if (!res) return json();
    EXPECT_EQ(res->status, 200) << res->body;
    const json job = json::parse(res->body);
    EXPECT_EQ(job.value("status", ""), "succeeded") << res->body;
    const httplib::Result result = client_->Get(("/v1/jobs/" + job.at("id").get<std::string>() + "/result").c_str());
    EXPECT_TRUE(result);
    return result ? json::parse(result->body) : json();
  };
  const json a = run(spelt), b = run(si);
  ASSERT_TRUE(a.contains("bands") && b.contains("bands"));
  const std::vector<double> eta_spelt = eta1_of(a), eta_si = eta1_of(b);
  ASSERT_EQ(eta_spelt.size(), eta_si.size());
  ASSERT_FALSE(eta_si.empty());
  double scale = 0.0;
  for (const double x : eta_si) scale = std::max(scale, std::abs(x));
  ASSERT_GT(scale, 0.0);
  for (std::size_t i = 0; i < eta_si.size(); ++i) EXPECT_NEAR(eta_spelt[i], eta_si[i], 1e-9 * scale) << i;
}

}  // namespace
}  // namespace aeroresp::server
