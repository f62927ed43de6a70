#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/resources.hpp"
#include "api/validation/schema_validation.hpp"
#include "api/inputs/surface_catalog.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_of;

json flutter_example(const char* name) {
  const auto text = resource(std::string("api/examples/") + name);
  if (!text) throw std::runtime_error(std::string(name) + " is not embedded");
  return json::parse(*text);
}

void expect_valid_result(const json& result) {
  EXPECT_NO_THROW(validate_against_schema(result, "schemas/flutter.result.schema.json")) << result.dump().substr(0, 400);
}

void expect_flutter_invalid(const json& job, const std::string& pointer, int status = 422) {
  const Problem p = problem_of(job);
  EXPECT_EQ(p.status, status) << p.to_json().dump();
  EXPECT_EQ(p.pointer, pointer) << p.to_json().dump();
  EXPECT_FALSE(p.detail.empty());
}

double boundary_speed(const json& result, std::size_t mach_index = 0) {
  const json& b = result.at("boundary").at(mach_index);
  return b.at("speed").is_null() ? NAN : b.at("speed").get<double>();
}

TEST(FlutterJob, TypicalSectionExampleRunsAndMatchesTheResultSchema) {
  const json result = run_job(flutter_example("flutter.json"));
  expect_valid_result(result);
  EXPECT_EQ(result.at("units").at("speed"), "U/(b omega_alpha)");
  ASSERT_EQ(result.at("branches").size(), 2u);
  // The bending-torsion onset of this section (a = -0.4, x_alpha = 0.2, r_alpha = 0.5, mu = 10,
  // sigma = 0.5) is the frequency-coalescence flutter between omega_h and omega_alpha.
  const json& first = result.at("boundary").at(0);
  ASSERT_FALSE(first.at("speed").is_null());
  EXPECT_GT(first.at("speed").get<double>(), 1.0);
  EXPECT_LT(first.at("speed").get<double>(), 3.0);
  EXPECT_GT(first.at("frequency").get<double>(), 0.5);
  EXPECT_LT(first.at("frequency").get<double>(), 1.0);
  EXPECT_TRUE(first.at("onset").get<bool>());
  EXPECT_TRUE(result.at("warnings").empty()) << result.at("warnings").dump();
}

TEST(FlutterJob, KAndPkAgreeAtTheTypicalSectionFlutterPoint) {
  json job = flutter_example("flutter.json");
  job["speed"]["count"] = 351;
  const json pk = run_job(job);
  job["method"] = "k";
  const json k = run_job(job);
  expect_valid_result(k);
  EXPECT_NEAR(boundary_speed(k), boundary_speed(pk), 0.005 * boundary_speed(pk));
  EXPECT_NEAR(k.at("boundary").at(0).at("frequency").get<double>(), pk.at("boundary").at(0).at("frequency").get<double>(),
              0.005);
}

TEST(FlutterJob, CatalogSurfaceExampleReportsComputedAgainstMeasured) {
  const json result = run_job(flutter_example("flutter_surface.json"));
  expect_valid_result(result);
  EXPECT_EQ(result.at("catalog"), "sws-3d-87");
  EXPECT_EQ(result.at("units").at("speed"), "m/s");
  // Table 4, SWS-3d-87: flutter at M = 1.935, 1650 ft/s, 122.2 cps.
  const json& measured = result.at("measured").at("flutter");
  EXPECT_DOUBLE_EQ(measured.at("mach").get<double>(), 1.935);
  EXPECT_NEAR(measured.at("speed_mps").get<double>(), 1650 * 0.3048, 0.01);
  const json& ratios = result.at("computed_vs_measured");
  ASSERT_TRUE(ratios.is_object());
  EXPECT_NEAR(ratios.at("speed_ratio").get<double>(), boundary_speed(result) / measured.at("speed_mps").get<double>(), 1e-12);
  // The seed calls 2-D strip correlation "only fair": within a factor 1.5 either way.
  EXPECT_GT(ratios.at("speed_ratio").get<double>(), 1.0 / 1.5);
  EXPECT_LT(ratios.at("speed_ratio").get<double>(), 1.5);
  // Pitch, bending and torsion: three branches; more than one goes unstable in the range.
  EXPECT_EQ(result.at("branches").size(), 3u);
  int onsets = 0;
  for (const json& c : result.at("flutter")) onsets += c.at("onset").get<bool>() ? 1 : 0;
  EXPECT_GE(onsets, 2);
}

TEST(FlutterJob, KAndPkAgreeOnEveryOnsetOfTheCatalogSurface) {
  json job = flutter_example("flutter_surface.json");
  const json pk = run_job(job);
  job["method"] = "k";
  const json k = run_job(job);
  expect_valid_result(k);
  std::vector<json> pk_onsets, k_onsets;
  for (const json& c : pk.at("flutter")) if (c.at("onset").get<bool>()) pk_onsets.push_back(c);
  for (const json& c : k.at("flutter")) if (c.at("onset").get<bool>()) k_onsets.push_back(c);
  ASSERT_EQ(pk_onsets.size(), k_onsets.size());
  ASSERT_GE(pk_onsets.size(), 2u);
  for (std::size_t i = 0; i < pk_onsets.size(); ++i) {
    const double u = pk_onsets[i].at("speed").get<double>(), f = pk_onsets[i].at("frequency").get<double>();
    EXPECT_NEAR(k_onsets[i].at("speed").get<double>(), u, 0.005 * u) << i;
    EXPECT_NEAR(k_onsets[i].at("frequency").get<double>(), f, 0.005 * f) << i;
    EXPECT_EQ(k_onsets[i].at("mode"), pk_onsets[i].at("mode")) << i;
  }
}

TEST(FlutterJob, InlineSurfaceEqualsTheCatalogEntry) {
  const json* document = surface_catalog_document("sws-3d-87");
  ASSERT_NE(document, nullptr);
  json inline_job = flutter_example("flutter_surface.json");
  inline_job["model"] = {{"swept_surface", document->at("surface")}};
  inline_job["mach"] = {1.935};
  inline_job["density_kgpm3"] = document->at("measured").at("flutter").at("density_kgpm3");
  const json inline_result = run_job(inline_job);
  const json catalog_result = run_job(flutter_example("flutter_surface.json"));
  EXPECT_DOUBLE_EQ(boundary_speed(inline_result), boundary_speed(catalog_result));
  EXPECT_FALSE(inline_result.contains("measured"));
}

TEST(FlutterJob, GolandWingBySurfaceJob) {
  // Goland (1945) as tabulated by Patil, Hodges & Cesnik (2001): 137 m/s, 70.7 rad/s at sea level.
  const json job = json::parse(R"({"kind":"flutter","model":{"swept_surface":{"semispan_m":6.096,"root_chord_m":1.8288,
    "tip_chord_m":1.8288,"sweep_deg":0,"elastic_axis_chord_fraction":0.33,"cg_chord_fraction":0.43,"mass_kg_per_m":35.71,
    "inertia_kgm2_per_m":8.64,"ei_nm2":9.77e6,"gj_nm2":0.987e6,"modes":{"bending":2,"torsion":2}}},
    "aerodynamics":"theodorsen","method":"pk","speed":{"from":80,"to":200,"count":61},"density_kgpm3":1.225})");
  const json result = run_job(job);
  expect_valid_result(result);
  EXPECT_EQ(result.at("model").at("stiffness"), "rayleigh_ritz");
  for (const json& w : result.at("warnings")) EXPECT_EQ(w.at("detail").get<std::string>().find("coincide"), std::string::npos) << w;
  EXPECT_NEAR(boundary_speed(result), 137.0, 0.07 * 137.0);
  EXPECT_NEAR(result.at("boundary").at(0).at("frequency").get<double>() * 2 * M_PI, 70.7, 0.07 * 70.7);
}

TEST(FlutterJob, PkNeverMissesTheKMethodsOnsetSilently) {
  // SWS-1 wing, pitch locked, the seed's (omega_h1/omega_alpha1)^2 = 0.0625, exact supersonic
  // at M = 1.6 (M cos(43.2 deg) = 1.17): the V-g onset must be found by p-k as well, or the
  // result must say that a p-k mode was lost.
  json surface = surface_catalog_document("sws-1-locked")->at("surface");
  surface["frequencies_hz"] = {{"bending", {53.5}}, {"torsion", {214.0}}};
  json job = {{"kind", "flutter"}, {"model", {{"swept_surface", surface}}}, {"aerodynamics", "supersonic"},
              {"method", "k"}, {"mach", {1.6}}, {"speed", {{"from", 50}, {"to", 1500}, {"count", 146}}},
              {"density_kgpm3", 0.925}};
  const json k = run_job(job);
  ASSERT_FALSE(k.at("boundary").at(0).at("speed").is_null());
  job["method"] = "pk";
  const json pk = run_job(job);
  expect_valid_result(pk);
  const bool agrees = !pk.at("boundary").at(0).at("speed").is_null() &&
                      std::abs(boundary_speed(pk) - boundary_speed(k)) < 0.02 * boundary_speed(k);
  EXPECT_TRUE(agrees || !pk.at("warnings").empty()) << pk.at("boundary").dump() << " vs " << k.at("boundary").dump();
}

TEST(FlutterJob, PistonTheoryApproachesSupersonicFlutterAtHighMach) {
  // Piston theory is the high-Mach limit of the linearized supersonic coefficients: on the
  // SWS-3d-87 surface the two flutter speeds close in as M grows (M cos(sweep) = 2.2, 5.8).
  const auto flutter_speed = [](const char* aerodynamics, double mach) {
    const json job = {{"kind", "flutter"}, {"model", {{"catalog", "sws-3d-87"}}}, {"aerodynamics", aerodynamics},
                      {"mach", {mach}}, {"density_kgpm3", 0.3}, {"speed", {{"from", 600}, {"to", 3000}, {"count", 97}}}};
    return boundary_speed(run_job(job));
  };
  const double gap3 = std::abs(flutter_speed("piston", 3.0) / flutter_speed("supersonic", 3.0) - 1.0);
  const double gap8 = std::abs(flutter_speed("piston", 8.0) / flutter_speed("supersonic", 8.0) - 1.0);
  EXPECT_LT(gap8, gap3);
  EXPECT_LT(gap3, 0.10);
  EXPECT_LT(gap8, 0.02);
}

TEST(FlutterJob, RectangularReplacementChordChangesTheSwsFlutterSpeedLittle) {
  // App. I: with b_r at 75 % span the aerodynamic integrals differ "very little" from the
  // tapered wing's; the flutter speeds by the two chords agree within a few percent.
  for (const char* aerodynamics : {"theodorsen", "supersonic"}) {
    json job = flutter_example("flutter_surface.json");
    job["aerodynamics"] = aerodynamics;
    job["speed"] = {{"from", 150}, {"to", 900}, {"count", 76}};
    const double reference = boundary_speed(run_job(job));
    job["model"]["aero_chord"] = "local";
    const double local = boundary_speed(run_job(job));
    EXPECT_NEAR(local, reference, 0.05 * reference) << aerodynamics;
    EXPECT_NE(local, reference) << aerodynamics;
  }
}

TEST(FlutterJob, PitchFreedomLowersTheSeedsFlutterBoundary) {
  // Seed App. I, 3-DOF (bending, torsion, pitch) against the locked 2-DOF case with its
  // parameters: mu_Omega = 30 (rho = 0.925 on the SWS-1 wing), (omega_h1/omega_alpha1)^2 =
  // 0.0625, velocity-component strips, exact supersonic at M = 1.8 (M_Omega = 1.31). The
  // speed index V_f/(omega_alpha1 b_0.75) falls as (omega_phi/omega_alpha1)^2 falls (Figs. 1, 9).
  json surface = surface_catalog_document("sws-1-98")->at("surface");
  surface.erase("pitch");
  surface.erase("measured_modes");  // App. I's parameters, not the SWS-1 vibration tests
  const auto speed_index = [&](std::optional<double> pitch_ratio_squared) {
    json s = surface;
    s["frequencies_hz"] = {{"bending", {53.5}}, {"torsion", {214.0}}};
    s["modes"] = {{"bending", 1}, {"torsion", 1}, {"pitch", pitch_ratio_squared.has_value()}, {"shapes", "seed_polynomials"}};
    if (pitch_ratio_squared) {
      s["frequencies_hz"]["pitch"] = 214.0 * std::sqrt(*pitch_ratio_squared);
      s["pitch"] = {{"axis_offset_m", 0.061722}};
    }
    const json job = {{"kind", "flutter"}, {"model", {{"swept_surface", s}}}, {"aerodynamics", "supersonic"},
                      {"mach", {1.8}}, {"density_kgpm3", 0.925}, {"speed", {{"from", 200}, {"to", 800}, {"count", 61}}}};
    const json result = run_job(job);
    return result.at("boundary").at(0).at("speed_index").get<double>();
  };
  const double locked = speed_index(std::nullopt), stiff = speed_index(1.0), soft = speed_index(0.2);
  EXPECT_LT(stiff, locked);
  EXPECT_LT(soft, stiff);
  EXPECT_GT(soft, 0.8 * locked);  // at M = 1.8 the boundary is above the seed's bucket
}

TEST(FlutterJob, ReportsProgressPerMachNumberAndStopsWhenCancelled) {
  json job = flutter_example("flutter.json");
  job["mach"] = {0.0, 0.0, 0.0};
  std::vector<double> fractions;
  JobContext context([&](double f) { fractions.push_back(f); return true; }, nullptr);
  run_job(job, context);
  ASSERT_EQ(fractions.size(), 3u);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  JobContext cancelling([](double) { return false; }, nullptr);
  EXPECT_THROW(run_job(job, cancelling), JobCancelled);
}

TEST(FlutterJob, RejectsBadTypicalSectionsWithTheirPointers) {
  json job = flutter_example("flutter.json");
  job["model"]["typical_section"]["mu"] = -5;
  expect_flutter_invalid(job, "/model/typical_section/mu");
  job = flutter_example("flutter.json");
  job["model"]["typical_section"]["r_alpha"] = 0;
  expect_flutter_invalid(job, "/model/typical_section/r_alpha");
  job["model"]["typical_section"]["r_alpha"] = 0.1;  // r_alpha^2 < x_alpha^2 = 0.04
  expect_flutter_invalid(job, "/model/typical_section/r_alpha");
  job = flutter_example("flutter.json");
  job["model"]["typical_section"]["sigma"] = -0.1;
  expect_flutter_invalid(job, "/model/typical_section/sigma");
  // Extreme values are the request's fault, with the field's pointer.
  for (const char* key : {"mu", "sigma", "g"}) {
    job = flutter_example("flutter.json");
    job["model"]["typical_section"][key] = 1e308;
    expect_flutter_invalid(job, std::string("/model/typical_section/") + key);
  }
}

// sigma = 0 is a section without a plunge spring (TypicalSection::validate admits it, the rule
// the api and the core now share): its flutter speed is the limit of sigma -> 0, which enters
// only as sigma^2 through the plunge stiffness.
TEST(FlutterJob, FreePlungeIsTheLimitOfASofterAndSofterPlungeSpring) {
  json job = flutter_example("flutter.json");
  job["model"]["typical_section"]["sigma"] = 0.0;
  const double free = boundary_speed(run_job(job));
  job["model"]["typical_section"]["sigma"] = 0.01;
  const double soft = boundary_speed(run_job(job));
  job["model"]["typical_section"]["sigma"] = 0.02;
  const double softer_twice = boundary_speed(run_job(job));
  EXPECT_NEAR(free, soft, 1e-3 * free);
  // Quadratic approach: the difference at 2 sigma is about four times that at sigma.
  EXPECT_NEAR((softer_twice - free) / (soft - free), 4.0, 0.5);
}

TEST(FlutterJob, TypicalSectionWithAFlapHasThreeCoordinatesAndFluttersEarlierUnbalanced) {
  json job = flutter_example("flutter_flap.json");
  const json balanced_job = [&] {
    json j = job;
    j["model"]["typical_section"]["flap"]["x_beta"] = 0.0;
    return j;
  }();
  const json result = run_job(job);
  expect_valid_result(result);
  EXPECT_EQ(result["model"]["coordinates"], json::array({"h", "alpha", "beta"}));
  ASSERT_EQ(result["branches"].size(), 3u);
  ASSERT_FALSE(result["flutter"].empty());
  const json balanced = run_job(balanced_job);
  ASSERT_FALSE(balanced["flutter"].empty());
  // Control-surface flutter: the flap's static unbalance couples it to plunge and pitch.
  EXPECT_LT(result["flutter"][0]["speed"].get<double>(), balanced["flutter"][0]["speed"].get<double>());
}

TEST(FlutterJob, RejectsBadFlapsWithTheirPointers) {
  json job = flutter_example("flutter_flap.json");
  job["model"]["typical_section"]["flap"]["c"] = 1.0;
  expect_flutter_invalid(job, "/model/typical_section/flap/c");
  job = flutter_example("flutter_flap.json");
  job["model"]["typical_section"]["flap"]["r_beta"] = -0.1;
  expect_flutter_invalid(job, "/model/typical_section/flap/r_beta");
  job = flutter_example("flutter_flap.json");
  job["model"]["typical_section"]["flap"]["x_beta"] = 0.3;  // no flap has S_beta^2 > m I_beta
  expect_flutter_invalid(job, "/model/typical_section/flap/r_beta");
  job = flutter_example("flutter_flap.json");
  job["model"]["typical_section"]["flap"]["frequency_ratio"] = -0.5;
  expect_flutter_invalid(job, "/model/typical_section/flap/frequency_ratio");
  job = flutter_example("flutter_flap.json");
  job["model"]["typical_section"]["flap"]["frequency_ratio"] = 1e6;  // beyond 100: a locked flap
  expect_flutter_invalid(job, "/model/typical_section/flap/frequency_ratio");
  job = flutter_example("flutter_flap.json");
  job["model"]["typical_section"]["flap"] = 3;
  expect_flutter_invalid(job, "/model/typical_section/flap");
}

TEST(FlutterJob, RejectsEmptyAndReversedSpeedRanges) {
  json job = flutter_example("flutter.json");
  job["speed"] = {{"from", 2.0}, {"to", 2.0}, {"count", 10}};
  expect_flutter_invalid(job, "/speed/to");
  job["speed"] = {{"from", 3.0}, {"to", 1.0}, {"count", 10}};
  expect_flutter_invalid(job, "/speed/to");
  job["speed"] = {{"from", 1.0}, {"to", 3.0}, {"count", 1}};
  expect_flutter_invalid(job, "/speed/count");
  job["speed"] = {{"from", 0.0}, {"to", 3.0}, {"count", 10}};
  expect_flutter_invalid(job, "/speed/from");
}

TEST(FlutterJob, RejectsBadSurfacesAndConditions) {
  json job = flutter_example("flutter_surface.json");
  job["model"]["catalog"] = "sws-9z";
  expect_flutter_invalid(job, "/model/catalog", 404);
  // SWS-1-98 fluttered at M = 1.35: M cos(43.2 deg) = 0.98 is subsonic normal to the elastic axis.
  job = flutter_example("flutter_surface.json");
  job["model"]["catalog"] = "sws-1-98";
  expect_flutter_invalid(job, "/mach/0");
  job = flutter_example("flutter_surface.json");
  job["mach"] = {2.0, 0.8};
  expect_flutter_invalid(job, "/mach/1");
  json surface = surface_catalog_document("sws-3d-87")->at("surface");
  job = flutter_example("flutter_surface.json");
  job["model"] = {{"swept_surface", surface}};
  job["mach"] = {1.935};
  expect_flutter_invalid(job, "/density_kgpm3");
  job["density_kgpm3"] = 1.0;
  job["model"]["swept_surface"]["mass_kg_per_m"] = -1.0;
  expect_flutter_invalid(job, "/model/swept_surface/mass_kg_per_m");
  // SweptSurface::validate's rules, at the fields of the job (not the object as a whole).
  for (const auto& [field, bad] : std::vector<std::pair<std::string, json>>{
           {"sweep_deg", 85.0}, {"tip_chord_m", 0.0}, {"cg_chord_fraction", 1.5}, {"ei_nm2", -1.0}}) {
    job["model"]["swept_surface"] = surface;
    job["model"]["swept_surface"][field] = bad;
    expect_flutter_invalid(job, "/model/swept_surface/" + field);
  }
  job["model"]["swept_surface"] = surface;
  // Seed polynomials have two bending shapes: the job's own rule, at a pointer of two tokens (it
  // was "modes~1bending").
  job["model"]["swept_surface"]["modes"] = {{"bending", 3}, {"torsion", 1}, {"shapes", "seed_polynomials"}};
  expect_flutter_invalid(job, "/model/swept_surface/modes/bending");
  job["model"]["swept_surface"] = surface;
  job["model"]["swept_surface"]["frequencies_hz"].erase("pitch");
  expect_flutter_invalid(job, "/model/swept_surface/frequencies_hz");
  job["model"]["swept_surface"] = surface;
  job["model"]["swept_surface"]["pitch"]["inertia_kgm2"] = 1e-6;  // less than the surface's own
  expect_flutter_invalid(job, "/model/swept_surface/pitch/inertia_kgm2");
  job["model"]["swept_surface"] = surface;
  job["model"]["swept_surface"].erase("frequencies_hz");  // Rayleigh-Ritz needs the pitch spring
  expect_flutter_invalid(job, "/model/swept_surface/pitch/stiffness_nm_per_rad");
}

}  // namespace
}  // namespace aeroresp::api
