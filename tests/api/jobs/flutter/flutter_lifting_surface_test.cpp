// "aerodynamics": "lifting_surface" in the flutter job: the Mach box
// lifting surface under the existing k and p-k solvers, Q(k) tabulated per Mach number for p-k,
// computed against measured for the catalog surfaces, and the MIT/WADC Table 4 comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>
#include <string>

#include "api/jobs/job_cost.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/inputs/surface_catalog.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

json catalog_job(const std::string& name, const std::string& method, double g) {
  return {{"kind", "flutter"},
          {"model", {{"catalog", name}, {"g", g}}},
          {"aerodynamics", "lifting_surface"},
          {"method", method},
          {"speed", {{"from", 100}, {"to", 1200}, {"count", 221}}}};
}

double measured_g(const std::string& name) {
  const json& g = surface_catalog_document(name)->at("measured").at("average_structural_damping_g");
  return g.is_number() ? g.get<double>() : 0.0;
}

// p-k on the tabulated Q(k) and the k method on the exact Q(k) find the same onset: at g = 0
// both solve the same harmonic problem, so they differ only by the table's interpolation error
// (measured 1e-4) and the crossings' linear interpolation between the speed/k points. (This
// failed while find_crossings judged the k method's onset by the adjacent point only: the
// V-g branch folds in speed at its zero here; flutter_solution_test covers that case.)
TEST(FlutterLiftingSurface, PkOnTheTabulatedTableAgreesWithTheKMethod) {
  const json pk = run_job(catalog_job("sws-3d-87", "pk", 0.0));
  const json k = run_job(catalog_job("sws-3d-87", "k", 0.0));
  EXPECT_EQ(pk.at("aerodynamics"), "lifting_surface");
  EXPECT_EQ(pk.at("model").at("lifting_surface_boxes"), 16);
  ASSERT_FALSE(pk.at("boundary")[0].at("speed").is_null());
  ASSERT_FALSE(k.at("boundary")[0].at("speed").is_null());
  EXPECT_TRUE(k.at("boundary")[0].at("onset").get<bool>());
  EXPECT_NEAR(pk.at("boundary")[0].at("speed").get<double>() / k.at("boundary")[0].at("speed").get<double>(), 1.0, 0.005);
  EXPECT_NEAR(pk.at("boundary")[0].at("frequency").get<double>() / k.at("boundary")[0].at("frequency").get<double>(), 1.0, 0.005);
  EXPECT_TRUE(pk.at("computed_vs_measured").is_object());
  EXPECT_TRUE(k.at("computed_vs_measured").is_object());
}

TEST(FlutterLiftingSurface, RejectsATypicalSectionAndSubsonicMach) {
  json section = json::parse(R"({"kind": "flutter", "aerodynamics": "lifting_surface",
      "model": {"typical_section": {"a": -0.2, "x_alpha": 0.1, "r_alpha": 0.5, "mu": 20, "sigma": 0.4}},
      "speed": {"from": 0.5, "to": 3, "count": 11}})");
  EXPECT_EQ(testing::problem_of(section).pointer, "/aerodynamics");
  json subsonic = catalog_job("sws-3d-87", "pk", 0.0);
  subsonic["mach"] = json::array({0.9});
  EXPECT_EQ(testing::problem_of(subsonic).pointer, "/mach/0");
}

// "thickness": true (local piston theory on the Mach box pressures, docs/physics/lifting-surface.md
// §4a) lowers SWS-3d-87's flutter speed (the 6 % double wedge's aerodynamic centre moves forward:
// 1.54 -> 1.30 of the test, Table 4 of docs/catalog/sws-stabilizers.md §5) and is refused for
// the strips (which have piston_second_order) and for a surface without thickness_ratio.
TEST(FlutterLiftingSurface, ThicknessLowersTheSws3dFlutterSpeedAndNeedsTheLiftingSurface) {
  json job = catalog_job("sws-3d-87", "pk", 0.028);
  const json flat = run_job(job);
  job["thickness"] = true;
  const json thick = run_job(job);
  EXPECT_TRUE(thick.at("model").at("thickness").get<bool>());
  const double ratio = thick.at("boundary")[0].at("speed").get<double>() / flat.at("boundary")[0].at("speed").get<double>();
  EXPECT_LT(ratio, 0.90);
  EXPECT_GT(ratio, 0.80);
  json strips = job;
  strips["aerodynamics"] = "supersonic";
  EXPECT_EQ(testing::problem_of(strips).pointer, "/thickness");
  json no_thickness = job;
  no_thickness["model"] = {{"swept_surface", surface_catalog_document("sws-3d-87")->at("surface")}};
  no_thickness["model"]["swept_surface"]["thickness_ratio"] = 0.0;
  no_thickness["mach"] = {1.935};
  no_thickness["density_kgpm3"] = 0.67;
  EXPECT_EQ(testing::problem_of(no_thickness).pointer, "/thickness");
}

// The cost estimate counts the Mach box march (calibrated on lifting_surface_bench): a 16-box
// job at one Mach number is a fraction of a second (measured 0.1-0.8 s), 64 boxes over 100 Mach
// numbers (~2 hours of one core) is refused before it runs.
TEST(FlutterLiftingSurface, CostEstimateCountsTheMachBoxMarch) {
  json job = catalog_job("sws-3d-87", "pk", 0.0);
  const JobEstimate one = validate_job(job, JobLimits{});
  EXPECT_GT(one.work, 1.0e5);
  EXPECT_LT(one.work, 1.0e6);
  job["lifting_surface_boxes"] = 64;
  job["mach"] = json::array();
  for (int i = 0; i < 100; ++i) job["mach"].push_back(1.2 + 0.01 * i);
  const Problem p = testing::problem_from([&] { validate_job(job, JobLimits{}); });
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.type, problem_type("job-too-large"));
}

// MIT/WADC report (seed 002), Table 4 again, on the structures tuned to the vibration tests
// (the catalog's default: Table 4's f_1, f_2 and the locked f_hN, f_alphaN reproduced; docs/
// catalog/sws-stabilizers.md §3a): every column at the nine fluttering configurations' measured
// Mach number and density, p-k over 100-1200 m/s, Table 4's g_av on every mode (0 for SWS-1-98,
// whose g_av the OCR lost). Ratios computed / measured (speed, frequency); NAN: no onset up to
// 1200 m/s, or the strips' section Mach M cos(Omega) is not supersonic (SWS-1-98). The table
// of docs/catalog/sws-stabilizers.md §5.
struct Table4Ratios {
  double speed = NAN, frequency = NAN;
};
struct Table4Row {
  const char* name;
  bool fully_in_stream;  // Table 4's remarks: not an injection or retraction flutter
  Table4Ratios supersonic, piston, piston_second_order, theodorsen, lifting_surface, lifting_surface_thickness;
};
constexpr double kNone = NAN;
const Table4Row kTable4OnTunedStructures[] = {
    // name, fully in the stream, then supersonic strips, piston, piston second order, Theodorsen,
    // lifting surface (16 boxes), lifting surface with thickness.
    {"sws-1-98", true, {kNone, kNone}, {kNone, kNone}, {kNone, kNone}, {0.586, 1.146}, {0.888, 1.079}, {0.799, 1.031}},
    {"sws-1c-48", false, {0.951, 1.451}, {1.164, 1.427}, {1.057, 1.377}, {0.497, 0.955}, {0.966, 1.190}, {0.854, 1.118}},
    {"sws-1d-locked", false, {0.617, 1.187}, {kNone, kNone}, {1.005, 1.170}, {0.409, 0.818}, {kNone, kNone}, {1.121, 1.167}},
    {"sws-1e-74", true, {0.282, 0.445}, {1.141, 1.136}, {1.019, 1.096}, {0.513, 0.786}, {0.739, 0.750}, {0.671, 0.717}},
    {"sws-2-locked", false, {0.379, 0.509}, {kNone, kNone}, {1.352, 1.268}, {0.506, 0.787}, {kNone, kNone}, {1.336, 1.168}},
    {"sws-3a-63", false, {1.250, 1.768}, {1.495, 1.746}, {1.370, 1.697}, {0.662, 1.206}, {1.344, 1.516}, {1.193, 1.439}},
    {"sws-3b-53", false, {1.184, 1.519}, {1.402, 1.510}, {1.294, 1.465}, {0.639, 1.054}, {1.225, 1.288}, {1.092, 1.215}},
    {"sws-3c-74", true, {1.209, 1.596}, {1.448, 1.584}, {1.333, 1.543}, {0.660, 1.145}, {1.306, 1.382}, {1.170, 1.320}},
    {"sws-3d-87", true, {1.256, 1.659}, {1.674, 1.602}, {1.472, 1.530}, {0.666, 1.037}, {1.538, 1.379}, {1.295, 1.285}},
};

json table4_job(const std::string& name, const std::string& aerodynamics, bool thickness) {
  json job = catalog_job(name, "pk", measured_g(name));
  job["aerodynamics"] = aerodynamics;
  if (thickness) job["thickness"] = true;
  return job;
}

Table4Ratios table4_ratios(const std::string& name, const std::string& aerodynamics, bool thickness = false) {
  const json job = table4_job(name, aerodynamics, thickness);
  if (aerodynamics != "lifting_surface" && aerodynamics != "theodorsen" && name == "sws-1-98") return {};  // M cos(Omega) = 0.98
  const json r = run_job(job);
  const json& ratio = r.at("computed_vs_measured");
  if (!ratio.is_object()) return {};
  return {ratio.at("speed_ratio").get<double>(), ratio.at("frequency_ratio").get<double>()};
}

bool within_goal(const Table4Ratios& r) { return std::abs(r.speed - 1.0) <= 0.15 && std::abs(r.frequency - 1.0) <= 0.20; }

void expect_ratios(const Table4Ratios& computed, const Table4Ratios& table, const std::string& what) {
  if (std::isnan(table.speed)) {
    EXPECT_TRUE(std::isnan(computed.speed)) << what << " " << computed.speed;
    return;
  }
  EXPECT_NEAR(computed.speed, table.speed, 0.003) << what;
  EXPECT_NEAR(computed.frequency, table.frequency, 0.003) << what;
}

TEST(FlutterLiftingSurface, SlowMitTable4AgainOnTheTunedStructures) {
  int within_ls = 0, within_thick = 0;
  for (const Table4Row& row : kTable4OnTunedStructures) {
    const Table4Ratios sup = table4_ratios(row.name, "supersonic"), p1 = table4_ratios(row.name, "piston"),
                       p2 = table4_ratios(row.name, "piston_second_order"), th = table4_ratios(row.name, "theodorsen"),
                       ls = table4_ratios(row.name, "lifting_surface"), lt = table4_ratios(row.name, "lifting_surface", true);
    std::printf("    {\"%s\", %s, {%.3f, %.3f}, {%.3f, %.3f}, {%.3f, %.3f}, {%.3f, %.3f}, {%.3f, %.3f}, {%.3f, %.3f}},\n", row.name,
                row.fully_in_stream ? "true" : "false", sup.speed, sup.frequency, p1.speed, p1.frequency, p2.speed,
                p2.frequency, th.speed, th.frequency, ls.speed, ls.frequency, lt.speed, lt.frequency);
    const std::string n = row.name;
    expect_ratios(sup, row.supersonic, n + " supersonic");
    expect_ratios(p1, row.piston, n + " piston");
    expect_ratios(p2, row.piston_second_order, n + " piston_second_order");
    expect_ratios(th, row.theodorsen, n + " theodorsen");
    expect_ratios(ls, row.lifting_surface, n + " lifting_surface");
    expect_ratios(lt, row.lifting_surface_thickness, n + " lifting_surface thickness");
    within_ls += within_goal(ls) ? 1 : 0;
    within_thick += within_goal(lt) ? 1 : 0;
  }
  std::printf("within +-15 %%/+-20 %%: lifting surface %d, with thickness %d\n", within_ls, within_thick);
  // The goal is 7 of 9 (docs/catalog/sws-stabilizers.md §5 says why it is not reached): 2 and 2.
  EXPECT_EQ(within_ls, 2);
  EXPECT_EQ(within_thick, 2);
}

// Box-count convergence of the Table 4 flutter points (as the steady checks of
// docs/physics/lifting-surface.md §3), on the tuned structures: 16 -> 32 boxes per semispan
// moves the onset speed up by 5.0 % (SWS-1-98), 3.3 % (SWS-1e-74), 3.5 % (SWS-3d-87) and the
// frequency by at most 3.6 %, the step 24 -> 32 smaller than 16 -> 24; well below the scatter
// against the tests (-33 % .. +54 %). (App. I's structures: at most 3.2 % and 2.3 %.)
TEST(FlutterLiftingSurface, SlowTable4FlutterPointsConvergeWithTheBoxCount) {
  for (const char* name : {"sws-1-98", "sws-1e-74", "sws-3d-87"}) {
    json coarse_job = catalog_job(name, "pk", measured_g(name)), fine_job = coarse_job;
    fine_job["lifting_surface_boxes"] = 32;
    const json coarse = run_job(coarse_job).at("boundary")[0], fine = run_job(fine_job).at("boundary")[0];
    ASSERT_FALSE(coarse.at("speed").is_null()) << name;
    ASSERT_FALSE(fine.at("speed").is_null()) << name;
    const double ds = fine.at("speed").get<double>() / coarse.at("speed").get<double>() - 1.0;
    const double df = fine.at("frequency").get<double>() / coarse.at("frequency").get<double>() - 1.0;
    EXPECT_GT(ds, 0.0) << name;  // the same sign for all three: the first-order error's
    EXPECT_LT(ds, 0.055) << name;
    EXPECT_LT(std::abs(df), 0.04) << name;
  }
}

// A tunnel condition of a run without flutter (Table 4's "No flutter" rows): Mach number, speed
// and density (from mu_f as the catalog's flutter points: rho = m_0 / (pi mu b_0^2)).
struct TunnelCondition {
  std::string name;
  double mach, speed_mps, density_kgpm3;
};

// Every run without flutter of the catalog, at its start and end where Table 4 gives M, v and
// mu there. A run whose Mach number falls (SWS-3e-120, 1.965 -> 1.25; SWS-1 locked 1.65 ->
// 1.35) is also sampled in between, mu interpolated linearly in M; where the OCR lost the end
// speed (SWS-3e) it follows from the start's stagnation temperature held constant, an upper
// bound for a blowdown tunnel whose stagnation temperature falls during the run (a higher test
// speed makes the check stricter).
std::vector<TunnelCondition> runs_without_flutter() {
  std::vector<TunnelCondition> out;
  for (const std::string& name : surface_catalog_names()) {
    const json& document = *surface_catalog_document(name);
    const json& measured = document.at("measured");
    const double m0 = measured.at("root_mass_kg_per_m_streamwise").get<double>();
    const double b0 = 0.5 * document.at("surface").at("root_chord_m").get<double>();
    const auto density = [&](double mu) { return m0 / (std::numbers::pi * mu * b0 * b0); };
    for (const json& run : measured.at("runs_without_flutter")) {
      const auto machs = run.at("mach").get<std::vector<double>>();
      const auto speeds = run.at("speed_mps").get<std::vector<double>>();
      const auto mus = run.at("mass_ratio_mu").get<std::vector<double>>();
      out.push_back({name, machs[0], speeds[0], density(mus[0])});
      if (mus.size() < 2) continue;  // the end's mu is lost: the end is not checked
      if (machs.size() < 2) {
        if (speeds.size() == 2) out.push_back({name, machs[0], speeds[1], density(mus[1])});
        continue;
      }
      const double gas = 1.4 * 287.05, a0 = speeds[0] / machs[0];
      const double stagnation = a0 * a0 / gas * (1.0 + 0.2 * machs[0] * machs[0]);
      for (int i = 1; i <= 5; ++i) {
        const double t = i / 5.0, mach = machs[0] + t * (machs[1] - machs[0]);
        const double speed = i == 5 && speeds.size() == 2
                                 ? speeds[1]
                                 : mach * std::sqrt(gas * stagnation / (1.0 + 0.2 * mach * mach));
        out.push_back({name, mach, speed, density(mus[0] + t * (mus[1] - mus[0]))});
      }
    }
  }
  return out;
}

double lowest_onset(const std::string& name, double mach, double density, const json& model_extra = json::object()) {
  json job = catalog_job(name, "pk", measured_g(name));
  job["mach"] = json::array({mach});
  job["density_kgpm3"] = density;
  for (const auto& [key, value] : model_extra.items()) job["model"][key] = value;
  const json result = run_job(job);
  const json& b = result.at("boundary")[0];
  return b.at("speed").is_null() ? std::numeric_limits<double>::infinity() : b.at("speed").get<double>();
}

// Table 4: SWS-3e-120 did not flutter over M 1.965-1.25, the locked SWS-1 and SWS-1b wings,
// SWS-1-105, SWS-1-138, SWS-3-53 and SWS-1-98's first run neither; nor are the SWS-3 wings
// locked expected to. Under the lifting surface
// (16 boxes, g_av, the structures tuned to the vibration tests) none of them may flutter at its
// test conditions: the lowest onset lies above the test speed at every condition (smallest margin
// 1.146, SWS-3e-120 at M 1.25; App. I's untuned structures had 1.016, SWS-1-105 at M 1.65;
// docs/catalog/sws-stabilizers.md §5).
TEST(FlutterLiftingSurface, SlowNoFlutterWhereTable4HasNone) {
  const std::vector<TunnelCondition> conditions = runs_without_flutter();
  ASSERT_GE(conditions.size(), 25u);
  double smallest_margin = std::numeric_limits<double>::infinity();
  for (const TunnelCondition& c : conditions) {
    const double onset = lowest_onset(c.name, c.mach, c.density_kgpm3);
    EXPECT_GT(onset, c.speed_mps) << c.name << " at M " << c.mach << ", " << c.speed_mps << " m/s";
    smallest_margin = std::min(smallest_margin, onset / c.speed_mps);
  }
  EXPECT_NEAR(smallest_margin, 1.146, 0.003);  // SWS-3e-120 at M 1.25 (tuned structures)
  // The SWS-3 wings locked (the report's 45 % bending-torsion margin; Table 4 has no locked
  // SWS-3 run): no onset up to 1200 m/s at SWS-3-53's run and at SWS-3a...3d's flutter points.
  const json locked = {{"modes", {{"bending", 1}, {"torsion", 1}, {"pitch", false}, {"shapes", "seed_polynomials"}}}};
  for (const TunnelCondition& c : conditions)
    if (c.name == "sws-3-53") EXPECT_TRUE(std::isinf(lowest_onset(c.name, c.mach, c.density_kgpm3, locked)));
  for (const char* name : {"sws-3a-63", "sws-3b-53", "sws-3c-74", "sws-3d-87"}) {
    const json& point = surface_catalog_document(name)->at("measured").at("flutter");
    EXPECT_TRUE(std::isinf(lowest_onset(name, point.at("mach").get<double>(), point.at("density_kgpm3").get<double>(), locked)))
        << name;
  }
}

// The quick ones of the above, in the default run: SWS-3e-120 at the end of its run (M 1.25,
// where its margin is smallest, 1.12), and the SWS-3 wings locked (the report designed them with
// a 45 % margin in bending-torsion flutter; no locked SWS-3 run is in Table 4, so they are checked
// at SWS-3d-87's flutter condition with the pitch mode removed: no onset up to 1200 m/s).
TEST(FlutterLiftingSurface, NoFlutterForSws3eAtMach125NorTheLockedSws3Wing) {
  const json& measured = surface_catalog_document("sws-3e-120")->at("measured");
  const double m0 = measured.at("root_mass_kg_per_m_streamwise").get<double>(), b0 = 0.127;
  const double density = m0 / (std::numbers::pi * 22.0 * b0 * b0);  // mu_f 22.0 at the run's end
  EXPECT_GT(lowest_onset("sws-3e-120", 1.25, density), 1.10 * 377.4);
  const json locked = {{"modes", {{"bending", 1}, {"torsion", 1}, {"pitch", false}, {"shapes", "seed_polynomials"}}}};
  EXPECT_EQ(lowest_onset("sws-3d-87", 1.935, 0.6688, locked), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace aeroresp::api
