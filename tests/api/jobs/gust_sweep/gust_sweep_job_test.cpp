#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/resources.hpp"
#include "api/validation/schema_validation.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_of;

json gust_sweep_example(const char* name = "api/examples/gust_sweep.json") { return json::parse(*resource(name)); }

TEST(GustSweepJob, ExampleRunsAndMatchesTheResultSchema) {
  const json r = run_job(gust_sweep_example());
  EXPECT_NO_THROW(validate_against_schema(r, "schemas/gust_sweep.result.schema.json"));
  ASSERT_EQ(r.at("rows").size(), 197u);
  // The inputs that set the answer are reported and consistent.
  const double u = r.at("velocity_mps").get<double>(), f = r.at("mode").at("frequency_hz").get<double>();
  EXPECT_NEAR(r.at("resonance_wavelength_m").get<double>(), u / f, 1e-9 * u / f);
  const auto& d = r.at("damping");
  EXPECT_NEAR(d.at("total").get<double>(), d.at("structural").get<double>() + d.at("aerodynamic").get<double>(), 1e-15);
  EXPECT_EQ(d.at("structural").get<double>(), 0.005);
  EXPECT_LT(std::abs(r.at("aerodynamic_stiffness_ratio").get<double>()), 0.1);  // the premise of (4.34)
  EXPECT_NEAR(r.at("strouhal").at("actual").get<double>(), f * r.at("characteristic_length_m").get<double>() / u, 1e-12);
  EXPECT_EQ(r.at("strouhal").at("critical"), json({1, 2, 3}));  // mode 1: odd (5.5)
  for (const auto& row : r.at("rows")) {
    EXPECT_NEAR(row.at("gust_frequency_hz").get<double>(), u / row.at("wavelength_m").get<double>(), 1e-9);
    EXPECT_GT(row.at("max_response").get<double>(), 0.0);
  }
  // Both separated regions give a local and a lagged load beside the four attached sections and the fins.
  int separated = 0;
  for (const auto& l : r.at("loads")) separated += l.at("source").get<std::string>().rfind("separated", 0) == 0;
  EXPECT_EQ(separated, 4);
  EXPECT_EQ(r.at("loads").size(), 9u);
  // The sweep spans the resonance (L_g ~ 450 m): a row there is flagged, and after 3 cycles the
  // response peaks close to it, far above the response at twice the resonant wavelength.
  const double l_res = r.at("resonance_wavelength_m").get<double>();
  std::size_t best = 0, flagged = 0;
  for (std::size_t i = 0; i < r["rows"].size(); ++i) {
    const auto& row = r["rows"][i];
    if (row["max_response"] > r["rows"][best]["max_response"]) best = i;
    if (row["at_resonance"].get<bool>()) {
      ++flagged;
      EXPECT_NEAR(row["wavelength_m"].get<double>() / l_res, 1.0, r["damping"]["total"].get<double>() * 1.02);
    }
  }
  EXPECT_GE(flagged, 1u);
  EXPECT_NEAR(r["rows"][best]["wavelength_m"].get<double>() / l_res, 1.0, 0.1);
  const std::size_t twice = static_cast<std::size_t>(std::lround((2.0 * l_res - 40.0) / 10.0));
  EXPECT_GT(r["rows"][best]["max_response"].get<double>(), 3.0 * r["rows"][twice]["max_response"].get<double>());
  // Nose and fins load the odd first mode in phase: force peaks near L_b/L_g = 1, 2 (eq. 5.3, Fig. 11a).
  const auto& peaks = r.at("extreme_force_wavelengths_m").at("max");
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(105.6067 / peaks[0].get<double>(), 2.0, 0.3);
  EXPECT_NEAR(105.6067 / peaks[1].get<double>(), 1.0, 0.2);
}

TEST(GustSweepJob, LbOverLgSweepGivesTheSameRowsAsWavelengths) {
  json by_ratio = gust_sweep_example();
  by_ratio.erase("wavelength_m");
  const double lb = 105.6067;
  by_ratio["lb_over_lg"] = {{"from", lb / 1000.0}, {"to", lb / 500.0}, {"count", 2}};
  json by_length = gust_sweep_example();
  by_length["wavelength_m"] = {{"from", 500.0}, {"to", 1000.0}, {"count", 2}};
  const json a = run_job(by_ratio), b = run_job(by_length);
  EXPECT_NEAR(a["rows"][0]["max_response"].get<double>(), b["rows"][1]["max_response"].get<double>(), 1e-12);
  EXPECT_NEAR(a["rows"][1]["lb_over_lg"].get<double>(), lb / 500.0, 1e-12);
}

TEST(GustSweepJob, TimeDomainSolutionAgreesWithTheClosedForm) {
  json j = gust_sweep_example();
  j["wavelength_m"] = {{"from", 60.0}, {"to", 1500.0}, {"count", 9}};
  const json closed = run_job(j);
  j["solution"] = "time_domain";
  const json stepped = run_job(j);
  for (std::size_t i = 0; i < closed["rows"].size(); ++i) {
    const double a = closed["rows"][i]["max_response"].get<double>(), b = stepped["rows"][i]["max_response"].get<double>();
    // Steps of 1/400 period miss the peak by up to (2 pi/400)^2/8 = 3e-5 of it.
    EXPECT_NEAR(b, a, 4e-5 * a) << closed["rows"][i]["wavelength_m"];
    EXPECT_LE(b, a * (1 + 1e-9));  // steps can only miss the peak
  }
}

TEST(GustSweepJob, SeparatedFlowAtFreeStreamConvectionKeepsTheAttachedDelays) {
  // kappa = 1 (U_bar = U): every separated load answers the gust at its station's x/U.
  json j = gust_sweep_example();
  for (auto& region : j["separated_flow"]) region["convection_velocity_ratio"] = 1.0;
  const json r = run_job(j);
  for (const auto& l : r.at("loads")) {
    EXPECT_NEAR(l["delay_s"].get<double>(), l["station_m"].get<double>() / r["velocity_mps"].get<double>(), 1e-15);
  }
}

TEST(GustSweepJob, CoupledSweepReportsEveryCoordinateAndPeaksNearTheModeResonance) {
  json j = gust_sweep_example("api/examples/gust_sweep_coupled.json");
  j["aero"] = "PP";
  j["wavelength_m"] = {{"from", 300.0}, {"to", 650.0}, {"count", 36}};
  const json r = run_job(j);
  EXPECT_NO_THROW(validate_against_schema(r, "schemas/gust_sweep.result.schema.json"));
  std::size_t best = 0;
  for (std::size_t i = 0; i < r["rows"].size(); ++i) {
    const auto& c = r["rows"][i]["coordinates"]["PP"];
    for (const char* name : {"y0", "phi", "eta1", "eta2", "xi1", "xi2", "beta_c"}) ASSERT_TRUE(c.contains(name)) << name;
    EXPECT_FALSE(c.contains("beta_c_dd"));
    EXPECT_EQ(r["rows"][i]["max_response"], c["eta1"]);
    if (r["rows"][i]["max_response"] > r["rows"][best]["max_response"]) best = i;
  }
  const double l_res = r["resonance_wavelength_m"].get<double>();
  EXPECT_NEAR(r["rows"][best]["wavelength_m"].get<double>() / l_res, 1.0, 0.06);
}

// The catalog C-5 as an inline vehicle with the attitude control switched off (a0 = a1 = b0 = 0).
json vehicle_without_autopilot() {
  json v = json::parse(*resource("api/catalog/vehicles/saturn-c5-like.json"));
  for (json& band : v.at("bands")) {
    for (const char* gain : {"a0", "a1_s", "b0"}) band.at("control")[gain] = 0.0;
  }
  return v;
}

// The autopilot blind to bending mode 1: the attitude sensor at the 80 s band's mode-1 slope
// node (61.25 m, where Y1' changes sign) and no flow-angle channel. The control then keeps the
// rigid body stable (the vehicle without any autopilot diverges at +0.48 1/s) but feeds no
// mode-1 slope or slope rate back to the gimbal.
json vehicle_with_autopilot_blind_to_mode_1() {
  json v = json::parse(*resource("api/catalog/vehicles/saturn-c5-like.json"));
  for (json& band : v.at("bands")) {
    band.at("control")["b0"] = 0.0;
    band.at("control")["attitude_sensor_station_m"] = 61.25;
  }
  return v;
}

json bending_sweep(const json& vehicle, const char* method, double from_m, double to_m, int count) {
  json job = {{"kind", "gust_sweep"}, {"vehicle", vehicle},   {"flight_time_s", 80}, {"mode", 1},
              {"amplitude_mps", 5},   {"cycles", 3},          {"method", method},
              {"wavelength_m", {{"from", from_m}, {"to", to_m}, {"count", count}}}};
  job["aero"] = std::string(method) == "coupled" ? json::array({"PP"}) : json("PP");
  return run_job(job);
}

double coupled_eta1(const json& row) { return row.at("coordinates").at("PP").at("eta1").get<double>(); }

TEST(GustSweepJob, CoupledAndSingleModeAgreeBelowResonanceWithoutTheAutopilot) {
  // Two independent solutions of the bending response (the report's one-degree-of-freedom
  // closed form, and the Duhamel convolution of the coupled model's impulse responses) agree
  // where the coupled model adds little: an autopilot that does not see mode 1, and gusts short
  // enough (300-380 m, resonance at 450 m) that the rigid body cannot follow (within 6.1 %).
  const json vehicle = vehicle_with_autopilot_blind_to_mode_1();
  const json single = bending_sweep(vehicle, "single_mode", 300, 380, 5);
  const json coupled = bending_sweep(vehicle, "coupled", 300, 380, 5);
  EXPECT_TRUE(coupled.at("stability").at("stable").get<bool>()) << coupled.at("stability");
  for (std::size_t i = 0; i < single.at("rows").size(); ++i) {
    const double q = single.at("rows").at(i).at("max_response").get<double>();
    EXPECT_NEAR(coupled_eta1(coupled.at("rows").at(i)), q, 0.07 * q) << "row " << i;
  }
}

TEST(GustSweepJob, WithoutAnyAutopilotTheBandIsUnstableAndTheMaximaAreWithheld) {
  // No control: the attitude diverges (root +0.48 1/s at 80 s, e-folding 2.1 s against an 8 s
  // record), so every maximum of the coupled sweep depends on how long the record runs.
  const json coupled = bending_sweep(vehicle_without_autopilot(), "coupled", 300, 380, 3);
  EXPECT_FALSE(coupled.at("stability").at("stable").get<bool>());
  EXPECT_NEAR(coupled.at("stability").at("max_real_part_per_s").get<double>(), 0.481, 0.01);
  ASSERT_EQ(coupled.at("warnings").size(), 1u) << coupled.at("warnings");
  EXPECT_EQ(coupled.at("warnings").at(0).at("code"), "unstable-band");
  EXPECT_EQ(coupled.at("warnings").at(0).at("pointer"), "/flight_time_s");
  for (const json& row : coupled.at("rows")) {
    EXPECT_TRUE(row.at("max_response").is_null());
    EXPECT_TRUE(row.at("coordinates").at("PP").at("eta1").is_null());
    EXPECT_GT(row.at("max_generalized_force").get<double>(), 0.0);  // the forcing is no response
  }
  // The single-mode model of the same band has no rigid body: its oscillator decays.
  const json single = bending_sweep(vehicle_without_autopilot(), "single_mode", 300, 380, 3);
  EXPECT_TRUE(single.at("stability").at("stable").get<bool>());
  EXPECT_NEAR(single.at("stability").at("max_real_part_per_s").get<double>(),
              -single.at("damping").at("total").get<double>() * 2.0 * std::numbers::pi * single.at("mode").at("frequency_hz").get<double>(),
              1e-9);
}

TEST(GustSweepJob, TheAutopilotDampsTheCoupledBendingResonance) {
  // With the catalog's rate gain the attitude sensor (50 m) feeds bending-slope rate back to the
  // gimbal: the coupled bending-1 root's damping ratio is ~0.05 against the single-mode model's
  // 0.0056 (structural + aerodynamic), and three resonant cycles build to about half the
  // single-mode peak. Without the autopilot the peak comes back to within 20 %
  // (docs/physics/gust-sweep.md, "Coupled against single-mode").
  const json catalog = "saturn-c5-like";
  auto peak = [](const json& result, bool coupled) {
    double best = 0.0;
    for (const json& row : result.at("rows")) best = std::max(best, coupled ? coupled_eta1(row) : row.at("max_response").get<double>());
    return best;
  };
  const double single = peak(bending_sweep(catalog, "single_mode", 380, 520, 15), false);
  const double with_autopilot = peak(bending_sweep(catalog, "coupled", 380, 520, 15), true);
  const double without = peak(bending_sweep(vehicle_with_autopilot_blind_to_mode_1(), "coupled", 380, 520, 15), true);
  EXPECT_LT(with_autopilot, 0.65 * single);
  EXPECT_GT(without, 0.8 * single);
  EXPECT_GT(without, 1.3 * with_autopilot);
}

TEST(GustSweepJob, CoupledExampleRunsAndMatchesTheResultSchema) {
  const json r = run_job(gust_sweep_example("api/examples/gust_sweep_coupled.json"));
  EXPECT_NO_THROW(validate_against_schema(r, "schemas/gust_sweep.result.schema.json"));
  EXPECT_TRUE(r["rows"][0]["coordinates"].contains("PWLG"));
}

TEST(GustSweepJob, ReportsProgressAboutEveryFivePercentAndStopsWhenCancelled) {
  for (const char* name : {"api/examples/gust_sweep.json", "api/examples/gust_sweep_coupled.json"}) {
    std::vector<double> seen;
    JobContext context([&](double f) { seen.push_back(f); return true; }, nullptr);
    run_job(gust_sweep_example(name), context);
    ASSERT_GE(seen.size(), 15u) << name;
    EXPECT_LE(seen.size(), 25u) << name;
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end())) << name;
    EXPECT_DOUBLE_EQ(seen.back(), 1.0) << name;

    int calls = 0;
    JobContext cancelling([&](double) { return ++calls < 3; }, nullptr);
    EXPECT_THROW(run_job(gust_sweep_example(name), cancelling), JobCancelled) << name;
    EXPECT_EQ(calls, 3) << name;
  }
}

TEST(GustSweepJob, BadSweepsAreRejectedWithTheFieldsPointer) {
  json j = gust_sweep_example();
  j["wavelength_m"]["count"] = 0;
  auto p = problem_of(j);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/wavelength_m/count");

  j = gust_sweep_example();
  j["wavelength_m"] = {{"from", 900.0}, {"to", 100.0}, {"count", 10}};
  p = problem_of(j);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.type, problem_type("invalid-value"));
  EXPECT_EQ(p.pointer, "/wavelength_m/from");
  EXPECT_NE(p.detail.find("exceeds"), std::string::npos);

  j = gust_sweep_example();
  j["amplitude_mps"] = -2.0;
  p = problem_of(j);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/amplitude_mps");

  j = gust_sweep_example();
  j["lb_over_lg"] = {{"from", 0.1}, {"to", 1.0}, {"count", 10}};  // both sweeps
  EXPECT_EQ(problem_of(j).status, 422);

  j = gust_sweep_example();
  j["wavelength_m"] = {{"from", 100.0}, {"to", 200.0}, {"count", 1}};
  EXPECT_EQ(problem_of(j).pointer, "/wavelength_m/count");
}

TEST(GustSweepJob, BadModelInputsAreRejectedWithTheFieldsPointer) {
  json j = gust_sweep_example();
  j["mode"] = 3;
  EXPECT_EQ(problem_of(j).pointer, "/mode");

  j = gust_sweep_example();
  j["aero"] = "PWLG";
  EXPECT_EQ(problem_of(j).pointer, "/aero");

  j = gust_sweep_example();
  j["separated_flow"][1]["load_station_m"] = 20.0;  // ahead of its separation point
  auto p = problem_of(j);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/separated_flow/1/load_station_m");

  j = gust_sweep_example("api/examples/gust_sweep_coupled.json");
  j["separated_flow"] = gust_sweep_example()["separated_flow"];
  EXPECT_EQ(problem_of(j).pointer, "/separated_flow");

  j = gust_sweep_example();
  j["vehicle"] = "no-such-vehicle";
  EXPECT_EQ(problem_of(j).status, 404);

  // A load that falls as the local angle grows damps negatively (eq. 4.31, D = -dCN/dalpha_s phi^2):
  // strong enough, the mode is unstable and has no bounded response.
  j = gust_sweep_example();
  j["separated_flow"][0]["dcn_dalpha_s"] = -400.0;
  p = problem_of(j);
  EXPECT_EQ(p.status, 422);
  EXPECT_NE(p.detail.find("unstable"), std::string::npos);
}


// The coupled sweep reports the coordinates asked for, load indicators among them.
TEST(GustSweepJob, CoupledSweepTakesLoadIndicators) {
  json j = gust_sweep_example("api/examples/gust_sweep_coupled.json");
  j["aero"] = "PP";
  j["wavelength_m"] = {{"from", 300.0}, {"to", 650.0}, {"count", 4}};
  j["coordinates"] = {"eta1", "lateral_acceleration@instrument_unit", "bending_moment@sic_sii_interstage"};
  const json r = run_job(j);
  EXPECT_NO_THROW(validate_against_schema(r, "schemas/gust_sweep.result.schema.json"));
  for (const auto& row : r["rows"]) {
    const auto& c = row["coordinates"]["PP"];
    EXPECT_EQ(c.size(), 3u);
    EXPECT_GT(c["lateral_acceleration@instrument_unit"].get<double>(), 0.0);
    EXPECT_GT(c["bending_moment@sic_sii_interstage"].get<double>(), 0.0);
    EXPECT_EQ(row["max_response"], c["eta1"]);
  }
  EXPECT_EQ(r["units"]["lateral_acceleration@instrument_unit"], "m/s^2");
  json bad = j;
  bad["coordinates"] = {"eta1", "bending_moment@nowhere"};
  EXPECT_EQ(testing::problem_of(bad).pointer, "/coordinates/1");
  json single = gust_sweep_example("api/examples/gust_sweep.json");
  single["coordinates"] = {"eta1"};
  EXPECT_EQ(testing::problem_of(single).pointer, "/coordinates");
}

}  // namespace
}  // namespace aeroresp::api
