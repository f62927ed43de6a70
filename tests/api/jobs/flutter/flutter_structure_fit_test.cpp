// Structures tuned to vibration tests in the flutter job: measured modes with identity, the fit
// and its refusals, inline generalized matrices, the tuned SWS catalog against MIT/WADC Table 4's
// coupled frequencies, and each onset's participation (docs/catalog/sws-stabilizers.md §3a).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/schema_validation.hpp"
#include "api/inputs/surface_catalog.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

json catalog_job(const std::string& name, const std::string& aerodynamics = "supersonic") {
  return {{"kind", "flutter"},
          {"model", {{"catalog", name}}},
          {"aerodynamics", aerodynamics},
          {"method", "pk"},
          {"speed", {{"from", 100}, {"to", 1200}, {"count", 111}}}};
}

const json& fitted_mode(const json& result, const std::string& configuration, const std::string& identity) {
  for (const json& m : result.at("structure").at("fit").at("modes")) {
    if (m.at("configuration") == configuration && m.at("identity") == identity) return m;
  }
  throw std::runtime_error("no " + configuration + " " + identity + " mode");
}

// MIT/WADC report (seed 002) Table 4: f_1 and f_2 of every pitched configuration, the coupled
// still-air frequencies with the pitch mechanism in. The tuned catalog structure reproduces
// them within 1 % wherever a physical fit exists; SWS-1c-48 and SWS-3-53 have none for f_1
// together with f_2 (it would need a negative root bending flexibility), so there f_2 is fitted
// and f_1 only compared. The locked tests (f_hN, f_alphaN) are reproduced within 1 % everywhere.
TEST(FlutterStructureFit, TunedCatalogReproducesTable4CoupledFrequencies) {
  const std::set<std::string> f1_not_fitted = {"sws-1c-48", "sws-3-53"};
  int pitched = 0;
  for (const std::string& name : surface_catalog_names()) {
    if (name.find("locked") != std::string::npos) continue;
    ++pitched;
    json job = catalog_job(name, "theodorsen");
    job["mach"] = {2.0};
    job["density_kgpm3"] = 0.6;
    const json r = run_job(job);
    const json& structure = r.at("structure");
    ASSERT_TRUE(structure.at("fit").at("fitted").get<bool>()) << name;
    EXPECT_EQ(r.at("model").at("stiffness"), "fitted_to_measured_modes") << name;
    const json& measured = surface_catalog_document(name)->at("measured");
    const auto table4 = measured.at("coupled_frequencies_hz").get<std::vector<double>>();
    const auto coupled = structure.at("coupled_frequencies_hz").get<std::vector<double>>();
    EXPECT_NEAR(coupled[1] / table4[1], 1.0, 0.01) << name;
    if (f1_not_fitted.count(name) == 0) {
      EXPECT_NEAR(coupled[0] / table4[0], 1.0, 0.01) << name;
    } else {
      EXPECT_FALSE(fitted_mode(r, "pitched", "first_bending").at("fitted").get<bool>()) << name;
    }
    for (const char* identity : {"first_bending", "torsion"}) {
      const json& m = fitted_mode(r, "locked", identity);
      EXPECT_LT(std::abs(m.at("residual").get<double>()), 0.01) << name << " " << identity;
    }
    for (const json& p : structure.at("fit").at("parameters")) {
      if (p.at("name") == "pitch_inertia_share") {
        EXPECT_GE(p.at("value").get<double>(), 0.0) << name;
        EXPECT_LE(p.at("value").get<double>(), 1.0) << name;
      }
      if (p.at("name") == "root_bending_flexibility") {
        EXPECT_GE(p.at("value").get<double>(), 0.0) << name;
      }
    }
    EXPECT_NO_THROW(validate_against_schema(r, "schemas/flutter.result.schema.json")) << name;
  }
  EXPECT_EQ(pitched, 11);
}

// The reconstruction, reproduced: App. I's structure (the fitting's whole inertia on the
// pitch diagonal, "fit": false) misses Table 4's f_2 by 29 % for SWS-1c-48, 23 % for SWS-3a-63
// and 21 % for SWS-3b-53; keeping about half of the added inertia as the fitting's (SWS-3d-87:
// 0.49, with no root flexibility) reproduces f_1 and f_2.
TEST(FlutterStructureFit, AppendixIStructureMissesTable4AndTheShareOfThePitchInertiaCloses) {
  const std::vector<std::pair<std::string, double>> f2_low = {{"sws-1c-48", 0.29}, {"sws-3a-63", 0.23}, {"sws-3b-53", 0.21}};
  for (const auto& [name, miss] : f2_low) {
    json job = catalog_job(name, "theodorsen");
    job["model"]["fit"] = false;
    job["mach"] = {2.0};
    job["density_kgpm3"] = 0.6;
    const json r = run_job(job);
    EXPECT_FALSE(r.at("structure").at("fit").at("fitted").get<bool>());
    EXPECT_EQ(r.at("model").at("stiffness"), "uncoupled_frequencies");
    const json& f2 = fitted_mode(r, "pitched", "pitch");
    EXPECT_NEAR(-f2.at("residual").get<double>(), miss, 0.01) << name;
  }
  json job = catalog_job("sws-3d-87");
  const json r = run_job(job);
  for (const json& p : r.at("structure").at("fit").at("parameters")) {
    if (p.at("name") == "pitch_inertia_share") {
      EXPECT_NEAR(p.at("value").get<double>(), 0.49, 0.02);
    }
    if (p.at("name") == "root_bending_flexibility") {
      EXPECT_NEAR(p.at("value").get<double>(), 0.0, 1e-9);
    }
  }
  // computed_vs_measured compares the still-air frequencies by identity.
  const json& frequencies = r.at("computed_vs_measured").at("still_air_frequencies");
  ASSERT_EQ(frequencies.size(), 3u);
  EXPECT_EQ(frequencies[0].at("identity"), "first_bending");
  EXPECT_NEAR(frequencies[0].at("ratio").get<double>(), 1.0, 0.01);
  EXPECT_EQ(frequencies[2].at("identity"), "second_bending");
  EXPECT_TRUE(frequencies[2].at("computed_hz").is_null());  // the three-mode model has no second bending
}

// A declared mode no physical structure reaches is refused with the mode's pointer: a pitched
// first frequency above the locked one (the locked structure is the pitched one constrained to
// phi = 0, so its lowest frequency bounds the pitched one from above for every share s >= 0
// and flexibility C_r >= 0).
TEST(FlutterStructureFit, RefusesAFitOutsideThePhysicalBoundsNamingTheMode) {
  json surface = surface_catalog_document("sws-3d-87")->at("surface");
  surface["measured_modes"]["pitched"][0]["frequency_hz"] = 70.0;  // above f_hN = 65.6 Hz
  json job = catalog_job("sws-3d-87");
  job["model"] = {{"swept_surface", surface}};
  job["mach"] = {1.935};
  job["density_kgpm3"] = 0.67;
  const Problem p = testing::problem_of(job);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer.rfind("/model/swept_surface/measured_modes/pitched/", 0), 0u) << p.pointer;
  EXPECT_NE(p.detail.find("no physical fit"), std::string::npos) << p.detail;
  surface = surface_catalog_document("sws-3d-87")->at("surface");
  surface["measured_modes"]["locked"][0]["identity"] = "flap";
  job["model"] = {{"swept_surface", surface}};
  EXPECT_EQ(testing::problem_of(job).pointer, "/model/swept_surface/measured_modes/locked/0/identity");
}

// Inline generalized matrices: the still-air frequencies are the generalized eigenvalues of
// (K, M) given (Eigen's solver on the same matrices here; the job's fit is off).
TEST(FlutterStructureFit, InlineGeneralizedMatricesGiveTheirOwnStillAirModes) {
  json surface = surface_catalog_document("sws-3d-87")->at("surface");
  surface.erase("measured_modes");
  const json mass = {{0.02, 0.0003, 0.004}, {0.0003, 0.00015, 0.0002}, {0.004, 0.0002, 0.003}};
  const json stiffness = {{4000.0, 0.0, 0.0}, {0.0, 400.0, 0.0}, {0.0, 0.0, 900.0}};
  surface["generalized_mass"] = mass;
  surface["generalized_stiffness"] = stiffness;
  json job = catalog_job("sws-3d-87");
  job["model"] = {{"swept_surface", surface}};
  job["mach"] = {1.935};
  job["density_kgpm3"] = 0.67;
  const json r = run_job(job);
  EXPECT_EQ(r.at("model").at("stiffness"), "given");
  Eigen::Matrix3d m, k;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = mass[i][j].get<double>(), k(i, j) = stiffness[i][j].get<double>();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> eig(k, m);
  const auto coupled = r.at("structure").at("coupled_frequencies_hz").get<std::vector<double>>();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(coupled[i], std::sqrt(eig.eigenvalues()(i)) / (2.0 * std::numbers::pi), 1e-9 * coupled[i]);
  EXPECT_EQ(r.at("model").at("generalized_mass")[0][1].get<double>(), 0.0003);
  surface["generalized_mass"] = {{1.0, 2.0}, {2.0, 1.0}};
  job["model"] = {{"swept_surface", surface}};
  EXPECT_EQ(testing::problem_of(job).pointer, "/model/swept_surface/generalized_mass");
}

// Each onset says what it is made of: fractions by coordinate and by still-air mode summing to
// one, and the mechanism naming the still-air modes that carry it.
TEST(FlutterStructureFit, EveryOnsetReportsItsParticipationAndMechanism) {
  const json r = run_job(catalog_job("sws-3d-87"));
  ASSERT_FALSE(r.at("flutter").empty());
  for (const json& c : r.at("flutter")) {
    const json& p = c.at("participation");
    ASSERT_TRUE(p.is_object());
    double by_coordinate = 0.0, by_mode = 0.0;
    for (const auto& [name, f] : p.at("coordinates").items()) by_coordinate += f.get<double>();
    for (const json& m : p.at("still_air_modes")) by_mode += m.at("fraction").get<double>();
    EXPECT_NEAR(by_coordinate, 1.0, 1e-9);
    EXPECT_NEAR(by_mode, 1.0, 1e-9);
    EXPECT_FALSE(p.at("mechanism").get<std::string>().empty());
  }
  EXPECT_EQ(r.at("computed_vs_measured").at("mechanism"), r.at("boundary")[0].at("participation").at("mechanism"));
  EXPECT_EQ(r.at("structure").at("mode_identity").size(), r.at("structure").at("coupled_frequencies_hz").size());
}

}  // namespace
}  // namespace aeroresp::api
