#include <gtest/gtest.h>

#include <cmath>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

json job(json extra = json::object()) {
  json j = {{"kind", "wind_response"},
            {"vehicle", "saturn-c5-like"},
            {"flight_times_s", {60, 70}},
            {"aero", {"II", "PP", "PWLG"}},
            {"wind", "profile-1-like"},
            {"coordinates", {"eta1", "xi1", "beta_c"}}};
  j.merge_patch(extra);
  return j;
}

using testing::problem_of;

TEST(WindResponseJob, BandsCarryWindowsResponsesExtremesAndRatios) {  // CR-326 Tables II-IV
  const json r = run_job(job());
  ASSERT_EQ(r.at("bands").size(), 2u);
  const auto& b70 = r["bands"][1];
  EXPECT_EQ(b70["flight_time_s"], 70.0);
  EXPECT_EQ(b70["window_m"], json({8573.0, 13940.0}));  // Table II
  EXPECT_EQ(b70["response_increment_m"], 12.5);
  const auto& alt = b70["altitude_m"];
  ASSERT_GT(alt.size(), 400u);
  EXPECT_GE(alt.front().get<double>(), 8573.0);
  EXPECT_LE(alt.back().get<double>(), 13940.0 + 1e-6);
  EXPECT_NEAR(alt[1].get<double>() - alt[0].get<double>(), 12.5, 1e-9);
  for (const char* rep : {"II", "PP", "PWLG"}) {
    EXPECT_EQ(b70["responses"][rep]["eta1"].size(), alt.size());
    const auto& e = b70["extremes"][rep]["eta1"];
    ASSERT_TRUE(e.contains("gumbel")) << e.dump();
    EXPECT_GE(e["expected_max"].get<double>(), e["local_average"].get<double>());
    // Paired selection: every representation has the reference's number of points.
    EXPECT_EQ(e["matched_points"], b70["extremes"]["PWLG"]["eta1"]["matched_points"]);
  }
  EXPECT_EQ(b70["pairing"]["eta1"]["reference"], "PWLG");
  // Ratios to PWLG: one row per band, coordinate and representation (the reference's own row
  // included), near 1 as CR-326 found.
  const auto& rows = r["ratios"]["rows"];
  EXPECT_EQ(r["ratios"]["reference"], "PWLG");
  ASSERT_EQ(rows.size(), 2u * 3u * 3u);
  for (const auto& row : rows) {
    if (row["representation"] == "PWLG") {
      EXPECT_TRUE(row["is_reference"].get<bool>());
      if (!row["average_ratio"].is_null()) EXPECT_EQ(row["average_ratio"], 1.0);
    }
    if (row["representation"] == "PP" && !row["observed_max_ratio"].is_null()) {
      EXPECT_NEAR(row["observed_max_ratio"].get<double>(), 1.0, 0.02) << row.dump();
    }
  }
}

TEST(WindResponseJob, InlineStepWindAndReferenceChoice) {
  const json r = run_job(job({{"wind", {{"builder", "step"}, {"magnitude_mps", 10.0}, {"start_altitude_m", 9000.0},
                                        {"from_m", 5000.0}, {"to_m", 14000.0}, {"step_m", 25.0}}},
                              {"flight_times_s", {70}}, {"reference", "II"}, {"include_responses", false}}));
  EXPECT_FALSE(r["bands"][0].contains("responses"));
  EXPECT_EQ(r["ratios"]["reference"], "II");
}

TEST(WindResponseJob, BadInputNamesTheField) {
  auto p = problem_of(job({{"wind", "profile-9"}}));
  EXPECT_EQ(p.status, 404);
  EXPECT_EQ(p.pointer, "/wind");
  p = problem_of(job({{"flight_times_s", {70, 75}}}));
  EXPECT_EQ(p.status, 422);  // unknown-band: a value outside the vehicle's bands
  EXPECT_EQ(p.pointer, "/flight_times_s/1");
  p = problem_of(job({{"coordinates", {"eta7"}}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/coordinates/0");  // the entry, not the list
  p = problem_of(job({{"aero", {"II"}}}));  // reference PWLG not run
  EXPECT_EQ(p.pointer, "/reference");
  p = problem_of(job({{"wind", {{"altitude_m", {9000, 9100}}, {"wind_mps", {1, 2}}}}}));  // misses the window
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/wind");
}


// Load indicators are coordinates like the model's, with their statistics.
TEST(WindResponseJob, LoadIndicatorsAreCoordinates) {
  const json r = run_job(job({{"flight_times_s", {70}}, {"coordinates", {"eta1", "alpha", "lateral_acceleration@30", "q_alpha"}}}));
  const auto& band = r.at("bands").at(0);
  for (const char* c : {"alpha", "lateral_acceleration@30", "q_alpha"}) {
    const auto& series = band.at("responses").at("PWLG").at(c);
    ASSERT_TRUE(series.is_array()) << c;
    double peak = 0.0;
    for (const auto& v : series) peak = std::max(peak, std::abs(v.get<double>()));
    EXPECT_GT(peak, 0.0) << c;
    EXPECT_TRUE(std::isfinite(peak)) << c;
  }
  // q alpha is alpha times the band's q, sample by sample.
  const auto& a = band.at("responses").at("II").at("alpha");
  const auto& qa = band.at("responses").at("II").at("q_alpha");
  const double ratio = qa.at(10).get<double>() / a.at(10).get<double>();
  for (std::size_t k = 0; k < a.size(); k += 50) {
    EXPECT_NEAR(qa.at(k).get<double>(), ratio * a.at(k).get<double>(), 1e-9 * std::abs(ratio * a.at(k).get<double>()) + 1e-12);
  }
  auto p = problem_of(job({{"coordinates", {"eta1", "lateral_acceleration@nowhere"}}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/coordinates/1");
  EXPECT_NE(p.detail.find("nowhere"), std::string::npos) << p.detail;
}

}  // namespace
}  // namespace aeroresp::api
