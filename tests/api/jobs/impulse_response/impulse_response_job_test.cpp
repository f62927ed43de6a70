#include <gtest/gtest.h>

#include <cmath>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "tests/api/problem_testing.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "core/dynamics/equations_of_motion.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

json impulse_example_job(json extra = json::object()) {
  json j = {{"kind", "impulse_response"}, {"vehicle", "saturn-c5-like"}, {"flight_time_s", 70},
            {"aero", {"II", "PP", "PWLG"}}, {"input", "impulse"},          {"duration_s", 20},
            {"integrator", "exact"},      {"output_dt_s", 0.01}};
  j.merge_patch(extra);
  return j;
}

using testing::problem_of;

TEST(ImpulseResponseJob, ResultHasEveryCoordinateRepresentationAndSection) {
  const json r = run_job(impulse_example_job());
  EXPECT_EQ(r.at("kind"), "impulse_response");
  EXPECT_EQ(r.at("time_s").size(), 2001u);
  for (const char* rep : {"II", "PP", "PWLG"}) {
    for (const char* c : {"y0", "phi", "eta1", "eta2", "xi1", "xi2", "beta_c"}) {
      ASSERT_EQ(r.at("responses").at(rep).at(c).size(), 2001u) << rep << " " << c;
      EXPECT_TRUE(r.at("decay").at(rep).contains(c));
      EXPECT_TRUE(r.at("events").at(rep).contains(c));
    }
    EXPECT_FALSE(r.at("responses").at(rep).contains("beta_c_dd"));  // internal auxiliaries
  }
  // Decay to about 1 % of the peak by 20 s (CR-326 §III.C), all but the drift.
  for (const char* c : {"eta1", "eta2", "xi1", "xi2", "beta_c"}) EXPECT_LT(r["decay"]["PWLG"][c].get<double>(), 0.03) << c;
  // Events alternate between extrema, with crossings between a MAX and a MIN of opposite sign.
  const auto& ev = r["events"]["PWLG"]["eta1"];
  ASSERT_GT(ev.size(), 10u);
  std::string last_extremum;
  for (const auto& e : ev) {
    const std::string type = e["type"];
    if (type == "CROSS") {
      EXPECT_NEAR(e["value"].get<double>(), 0.0, 1e-12);
      continue;
    }
    EXPECT_NE(type, last_extremum);
    last_extremum = type;
  }
  // Roots: stable but the drift; labelled.
  int origin = 0;
  for (const auto& root : r["eigenvalues"]) {
    if (std::hypot(root["re"].get<double>(), root["im"].get<double>()) < 1e-9) { ++origin; continue; }
    EXPECT_LT(root["re"].get<double>(), 0.0) << root.dump();
    EXPECT_FALSE(root["label"].get<std::string>().empty());
  }
  EXPECT_EQ(origin, 1);
  EXPECT_EQ(r["steady_state"]["phi"], 0.0);  // impulsive responses end at rest (Table XI)
}

TEST(ImpulseResponseJob, StateSpaceExportReproducesTheModel) {
  const json r = run_job(impulse_example_job({{"include_state_space", true}, {"aero", {"II"}}, {"duration_s", 0.1}}));
  const auto& ss = r.at("state_space");
  ASSERT_EQ(ss.at("states").size(), 18u);
  EXPECT_EQ(ss.at("inputs"), json({"N", "M", "Q1", "Q2", "alpha_w"}));
  const auto v = catalog_vehicle("saturn-c5-like");
  const auto sys = dynamics::assemble_equations_of_motion(*v->band_at(70.0), v->body).state_space();
  for (int i = 0; i < 18; ++i) {
    for (int j = 0; j < 18; ++j) EXPECT_DOUBLE_EQ(ss["F"][i][j].get<double>(), sys.F(i, j));
    for (int j = 0; j < 5; ++j) EXPECT_DOUBLE_EQ(ss["G"][i][j].get<double>(), sys.G(i, j));
  }
}

TEST(ImpulseResponseJob, IndicialStepHasSteadyStateAndPaperIntegratorRuns) {
  const json r = run_job(impulse_example_job({{"input", "step"}, {"integrator", "rk4-paper"}, {"aero", {"PWLG"}}, {"output_dt_s", 0.1}}));
  EXPECT_EQ(r.at("integrator"), "rk4-paper");
  EXPECT_TRUE(r.at("steady_state").at("y0_dot").is_number());
  EXPECT_GT(std::abs(r["steady_state"]["phi"].get<double>()), 0.0);
}

TEST(ImpulseResponseJob, BadInputNamesTheField) {
  auto p = problem_of(impulse_example_job({{"integrator", "euler"}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/integrator");
  p = problem_of(impulse_example_job({{"output_dt_s", 0}}));
  EXPECT_EQ(p.pointer, "/output_dt_s");
  p = problem_of(impulse_example_job({{"duration_s", -1}}));
  EXPECT_EQ(p.pointer, "/duration_s");
  p = problem_of(impulse_example_job({{"flight_time_s", 75}}));
  EXPECT_EQ(p.status, 422);  // unknown-band: a value outside the vehicle's bands
  EXPECT_EQ(p.pointer, "/flight_time_s");
  p = problem_of(impulse_example_job({{"output_dt_s", 1e-6}}));
  EXPECT_EQ(p.pointer, "/output_dt_s");
}


// Load indicators beside the model's coordinates. The acceleration at a station
// is the second derivative of the displacement there; the deltas of an impulse are apart.
TEST(ImpulseResponseJob, LoadIndicatorsBesideTheCoordinates) {
  const json r = run_job(impulse_example_job({{"aero", {"PWLG"}}, {"duration_s", 6}, {"output_dt_s", 0.002}, {"include_events", false},
                              {"load_indicators", {"lateral_displacement@instrument_unit", "lateral_acceleration@instrument_unit",
                                                   "bending_moment@sic_sii_interstage", "alpha"}}}));
  const auto& y = r.at("responses").at("PWLG").at("lateral_displacement@instrument_unit");
  const auto& a = r.at("responses").at("PWLG").at("lateral_acceleration@instrument_unit");
  ASSERT_EQ(y.size(), a.size());
  const double dt = 0.002;
  double peak = 0.0, worst = 0.0;
  for (std::size_t k = 500; k + 1 < a.size(); ++k) {  // after the forces (t > 1 s): smooth
    const double d2 = (y[k + 1].get<double>() - 2.0 * y[k].get<double>() + y[k - 1].get<double>()) / (dt * dt);
    peak = std::max(peak, std::abs(a[k].get<double>()));
    worst = std::max(worst, std::abs(d2 - a[k].get<double>()));
  }
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(worst, 2e-3 * peak);
  EXPECT_EQ(r.at("load_indicator_units").at("lateral_acceleration@instrument_unit"), "m/s^2 per (m/s)*s of wind");
  EXPECT_EQ(r.at("load_indicator_units").at("bending_moment@sic_sii_interstage"), "N m per (m/s)*s of wind");
  // alpha's delta is the flow angle's 1/U; the bending moment starts from rest.
  EXPECT_NEAR(r.at("load_indicator_deltas").at("PWLG").at("alpha").get<double>(), 1.0 / 401.6992822, 1e-9);  // 1/U at 70 s
  EXPECT_EQ(r.at("load_indicator_deltas").at("PWLG").at("bending_moment@sic_sii_interstage").get<double>(), 0.0);
  EXPECT_EQ(r.at("responses").at("PWLG").at("bending_moment@sic_sii_interstage").at(0).get<double>(), 0.0);

  auto p = problem_of(impulse_example_job({{"load_indicators", {"alpha", "bending_moment@nowhere"}}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/load_indicators/1");
  p = problem_of(impulse_example_job({{"load_indicators", {"eta1"}}}));
  EXPECT_EQ(p.pointer, "/load_indicators/0");
}

}  // namespace
}  // namespace aeroresp::api
