#include <gtest/gtest.h>

#include <cmath>

#include "api/jobs/job_kinds.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/outputs/plots/plot_labels.hpp"
#include "api/validation/problem.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_of;

json trajectory_job(json extra = json::object()) {
  json j = {{"kind", "trajectory_response"},
            {"vehicle", "saturn-c5-like"},
            {"wind", "profile-1-like"},
            {"flight_time_s", {{"from", 55}, {"to", 72}}},
            {"aero", {"PP", "PWLG"}},
            {"coordinates", {"eta1", "q_alpha", "bending_moment@sic_sii_interstage"}},
            {"output_dt_s", 0.1}};
  j.merge_patch(extra);
  return j;
}

TEST(TrajectoryResponseJob, HistoriesMaximaRatiosStabilityAndWarnings) {
  const json r = run_job(trajectory_job());
  EXPECT_EQ(r["kind"], "trajectory_response");
  EXPECT_EQ(r["coefficients"], "interpolated");
  const auto& time = r["history"]["time_s"];
  ASSERT_EQ(time.size(), 171u);  // 55-72 s every 0.1 s
  EXPECT_DOUBLE_EQ(time[0].get<double>(), 55.0);
  EXPECT_EQ(r["history"]["altitude_m"].size(), time.size());
  for (const char* rep : {"PP", "PWLG"}) EXPECT_EQ(r["history"]["responses"][rep]["eta1"].size(), time.size());
  // Maxima: one row per representation and coordinate, the largest |value| with its time.
  ASSERT_EQ(r["maxima"]["rows"].size(), 6u);
  for (const auto& row : r["maxima"]["rows"]) {
    const auto& values = r["history"]["responses"][row["representation"].get<std::string>()][row["coordinate"].get<std::string>()];
    double abs_max = 0.0;
    for (const auto& v : values) abs_max = std::max(abs_max, std::abs(v.get<double>()));
    EXPECT_DOUBLE_EQ(row["observed_abs_max"].get<double>(), abs_max);
    EXPECT_GE(row["time_s"].get<double>(), 55.0);
  }
  EXPECT_EQ(r["ratios"]["reference"], "PWLG");
  EXPECT_EQ(r["ratios"]["rows"].size(), 6u);
  // The bands at 60 and 70 s lie in the flight, both frozen-stable.
  ASSERT_EQ(r["stability"]["bands"].size(), 2u);
  EXPECT_TRUE(r["stability"]["bounded"].get<bool>());
  EXPECT_EQ(r["band_times_s"], json({50.0, 60.0, 70.0, 80.0}));
  EXPECT_TRUE(r["warnings"].is_array());
  EXPECT_EQ(r["integration"]["order"], 4);
}

TEST(TrajectoryResponseJob, FrozenCoefficientsAndTheFrozenOverlay) {
  const json f = run_job(trajectory_job({{"coefficients", {{"frozen_at_s", 60}}}}));
  EXPECT_EQ(f["coefficients"]["frozen_at_s"], 60.0);
  EXPECT_EQ(f["band_times_s"], json({60.0}));
  // Frozen: the altitude rises at the band's velocity (306.14 m/s).
  const auto& h = f["history"]["altitude_m"];
  EXPECT_NEAR(h[10].get<double>() - h[0].get<double>(), 306.1402606, 1e-6);

  const json c = run_job(trajectory_job({{"compare_frozen", true}}));
  ASSERT_EQ(c["frozen"]["bands"].size(), 2u);  // 60 and 70 s
  EXPECT_EQ(c["frozen"]["comparison"]["rows"].size(), 6u);
  for (const auto& row : c["frozen"]["comparison"]["rows"]) {
    EXPECT_GT(row["frozen_abs_max"].get<double>(), 0.0);
    EXPECT_NEAR(row["ratio"].get<double>(), 1.0, 0.3) << row.dump();  // the same vehicle and wind
  }
  // Its figures overlay the frozen bands.
  const auto* kind = find_job_kind("trajectory_response");
  ASSERT_NE(kind, nullptr);
  const auto figure = kind->figure(trajectory_job(), c, "trajectory_time_eta1");
  ASSERT_TRUE(figure);
  EXPECT_EQ(figure->series.size(), 2u + 2u * 2u);
  // The flight's lines first, in representation order and dashed as their representation is, then
  // each band's: labelled with its time, dashed, in the colour of the flight's line of the same
  // representation.
  const std::vector<std::string> codes = {"PWLG", "PP"};
  for (std::size_t r = 0; r < codes.size(); ++r) {
    EXPECT_EQ(figure->series[r].label, codes[r]);
    EXPECT_EQ(figure->series[r].dashed, plots::representation_dashed(codes[r]));
    for (std::size_t b = 0; b < 2; ++b) {
      const auto& overlay = figure->series[2 + 2 * b + r];
      EXPECT_EQ(overlay.label, codes[r] + (b == 0 ? " frozen at 60 s" : " frozen at 70 s"));
      EXPECT_TRUE(overlay.dashed);
      EXPECT_EQ(overlay.color, figure->series[r].color);
    }
  }
  EXPECT_EQ(figure->reference_lines.size(), 2u);  // the band times
  EXPECT_TRUE(kind->figure(trajectory_job(), c, "trajectory_altitude_q_alpha"));
  EXPECT_TRUE(kind->figure(trajectory_job(), c, "trajectory_stability"));
  EXPECT_FALSE(kind->figure(trajectory_job(), c, "trajectory_time_eta9"));
  EXPECT_EQ(kind->tables(c).size(), 5u);
}

TEST(TrajectoryResponseJob, BadInputNamesTheField) {
  auto p = problem_of(trajectory_job({{"flight_time_s", {{"from", 20}, {"to", 60}}}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/flight_time_s/from");
  p = problem_of(trajectory_job({{"flight_time_s", {{"from", 60}, {"to", 95}}}}));  // above the wind's top
  EXPECT_EQ(p.pointer, "/flight_time_s/to");
  p = problem_of(trajectory_job({{"flight_time_s", {{"from", 60}, {"to", 55}}}}));
  EXPECT_EQ(p.pointer, "/flight_time_s/to");
  p = problem_of(trajectory_job({{"coefficients", {{"frozen_at_s", 65}}}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/coefficients/frozen_at_s");
  p = problem_of(trajectory_job({{"coordinates", {"eta1", "eta7"}}}));
  EXPECT_EQ(p.pointer, "/coordinates/1");
  p = problem_of(trajectory_job({{"reference", "II"}}));
  EXPECT_EQ(p.pointer, "/reference");
  p = problem_of(trajectory_job({{"output_dt_s", 0}}));
  EXPECT_EQ(p.status, 422);
  p = problem_of(trajectory_job({{"coefficients", "frozen"}}));
  EXPECT_EQ(p.status, 422);
  p = problem_of(trajectory_job({{"coefficients", {{"frozen_at_s", 60}}}, {"compare_frozen", true}}));
  EXPECT_EQ(p.pointer, "/compare_frozen");
}

TEST(TrajectoryResponseJob, AFlightAboveTheWindsTopIsRefusedNamingTheEndTheAltitudeAndTheLastTimeSupported) {
  // The 40-100 s flight through profile-1-like (its table ends at 19,525 m): in vertical flight
  // from the bands' altitude at 40 s (2,723 m) the vehicle climbs past the table's top near
  // 85 s and reaches 28.9 km at 100 s.
  const auto p = problem_of(trajectory_job({{"flight_time_s", {{"from", 40}, {"to", 100}}}, {"aero", {"II", "PP", "PWLG"}}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/flight_time_s/to");
  EXPECT_NE(p.detail.find("the wind covers"), std::string::npos) << p.detail;
  EXPECT_NE(p.detail.find("-19525 m"), std::string::npos) << p.detail;  // the table's top
  const auto at = p.detail.find("reaches the wind's top at ");
  ASSERT_NE(at, std::string::npos) << p.detail;
  const double latest = std::stod(p.detail.substr(at + std::string("reaches the wind's top at ").size()));
  EXPECT_GT(latest, 80.0);
  EXPECT_LT(latest, 90.0);
  // The time it names is supported, a second later is not.
  EXPECT_NO_THROW(run_job(trajectory_job({{"flight_time_s", {{"from", 40}, {"to", latest}}}, {"output_dt_s", 0.5},
                                          {"aero", {"II"}}, {"reference", "II"}, {"coordinates", {"eta1"}}})));
  EXPECT_EQ(problem_of(trajectory_job({{"flight_time_s", {{"from", 40}, {"to", latest + 1.0}}}, {"output_dt_s", 0.5}})).pointer,
            "/flight_time_s/to");
}

TEST(TrajectoryResponseJob, TheEstimateGrowsWithTheFlightAndTheOverlay) {
  const auto short_flight = validate_job(trajectory_job(), JobLimits{});
  const auto long_flight = validate_job(trajectory_job({{"flight_time_s", {{"from", 40}, {"to", 85}}}}), JobLimits{});
  const auto overlay = validate_job(trajectory_job({{"compare_frozen", true}}), JobLimits{});
  EXPECT_GT(long_flight.work, short_flight.work);
  EXPECT_GT(overlay.work, short_flight.work);
  EXPECT_GT(short_flight.result_bytes, 171.0 * 6.0 * 10.0);
}

}  // namespace
}  // namespace aeroresp::api
