#include "api/inputs/surface_catalog.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "api/jobs/job_runner.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

TEST(SurfaceCatalog, HoldsTheSeedsFifteenTableFourConfigurations) {
  const auto names = surface_catalog_names();
  EXPECT_EQ(names.size(), 15u);
  for (const char* name : {"sws-1-locked", "sws-1-98", "sws-1c-48", "sws-2-locked", "sws-3d-87", "sws-3e-120"}) {
    EXPECT_NE(surface_catalog_document(name), nullptr) << name;
  }
  EXPECT_EQ(surface_catalog_document("sws-4"), nullptr);
}

TEST(SurfaceCatalog, FlutterPointsAgreeWithTableFourSpeedAndFrequencyIndices) {
  // Table 4 gives v_f, f_f and f_alphaN, and also v_f/(b_0.75 omega_alphaN) and
  // v_f/(b_0.75 omega_f): the catalog's values must reproduce both indices (this is what
  // fixed the OCR's f_f of SWS-1c-48 and f_alphaN of SWS-1d; docs/catalog/sws-stabilizers.md).
  int flutter_points = 0;
  for (const std::string& name : surface_catalog_names()) {
    const json& measured = surface_catalog_document(name)->at("measured");
    const json& point = measured.at("flutter");
    if (point.is_null()) continue;
    ++flutter_points;
    const double b = point.at("reference_semichord_m").get<double>();
    const double v = point.at("speed_mps").get<double>();
    const double f_alpha = measured.at("cantilever_frequencies_hz").at("torsion1").get<double>();
    const double f = point.at("frequency_hz").get<double>();
    EXPECT_NEAR(v / (b * 2 * M_PI * f_alpha), point.at("speed_index").get<double>(), 0.01 * point.at("speed_index").get<double>()) << name;
    EXPECT_NEAR(v / (b * 2 * M_PI * f), point.at("frequency_index").get<double>(), 0.01 * point.at("frequency_index").get<double>()) << name;
  }
  EXPECT_EQ(flutter_points, 9);
}

TEST(SurfaceCatalog, EverySurfaceBuildsAModelWhoseFirstCoupledFrequencyIsNearTheMeasuredOne) {
  // Table 4's first coupled frequency f_1 (pitch-bending with the flexure in, first bending
  // when locked) against the assumed-mode model's lowest natural frequency.
  for (const std::string& name : surface_catalog_names()) {
    const json job = {{"kind", "flutter"}, {"model", {{"catalog", name}}}, {"mach", {0.0}}, {"density_kgpm3", 1.0},
                      {"speed", {{"from", 100}, {"to", 200}, {"count", 2}}}};
    const json result = run_job(job);
    const double computed = result.at("model").at("natural_frequencies_hz").at(0).get<double>();
    const double measured = surface_catalog_document(name)->at("measured").at("coupled_frequencies_hz").at(0).get<double>();
    EXPECT_NEAR(computed, measured, 0.2 * measured) << name;
  }
}

}  // namespace
}  // namespace aeroresp::api
