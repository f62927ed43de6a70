#include "api/jobs/turbulence_response/turbulence_response_job.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "api/outputs/csv_export.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/outputs/plots/plot_catalog.hpp"
#include "api/validation/schema_validation.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_of;

json small_turbulence_job() {
  return {{"kind", "turbulence_response"},
          {"vehicle", "saturn-c5-like"},
          {"flight_times_s", {70}},
          {"coordinates", {"eta1", "eta2", "beta_c", "alpha", "q_alpha"}},
          {"spectrum", {{"form", "dryden"}, {"sigma_mps", 2.0}, {"scale_m", 300}}},
          {"frequency_hz", {{"from", 0.01}, {"to", 20}, {"count", 600}}},
          {"exceedance", {{"duration_s", 10}, {"probability", 0.01}}}};
}

TEST(TurbulenceResponseJob, AbsoluteLevelCountsCrossingsOfBothSigns) {
  // Loads are designed to |y|: a crossing of +y or -y has twice Rice's rate, so the level is
  // sigma sqrt(2 ln(2 N0 T / -ln(1 - p))), above the one-sided level; the band is stable.
  const json r = run_job(small_turbulence_job());
  const json& band = r.at("bands").at(0);
  EXPECT_TRUE(band.at("stability").at("stable").get<bool>());
  EXPECT_EQ(r.at("warnings"), json::array());
  for (const char* code : {"II", "PP", "PWLG"}) {
    for (const char* c : {"eta1", "beta_c", "alpha"}) {
      const double rms = band.at("rms").at(code).at(c).get<double>();
      const double n0 = band.at("zero_crossing_rate_hz").at(code).at(c).get<double>();
      const double abs_level = band.at("exceedance").at("abs_level").at(code).at(c).get<double>();
      EXPECT_NEAR(abs_level, rms * std::sqrt(2.0 * std::log(2.0 * n0 * 10.0 / -std::log1p(-0.01))), 1e-9 * rms);
      EXPECT_GT(abs_level, band.at("exceedance").at("level").at(code).at(c).get<double>());
    }
  }
}

TEST(TurbulenceResponseJob, ReportsRmsAndZeroCrossingsPerRepresentationAndCoordinate) {
  const json r = run_job(small_turbulence_job());
  validate_against_schema(r, "schemas/turbulence_response.result.schema.json");
  const json& band = r.at("bands").at(0);
  for (const char* code : {"II", "PP", "PWLG"}) {
    for (const char* c : {"eta1", "eta2", "beta_c", "alpha", "q_alpha"}) {
      const double rms = band.at("rms").at(code).at(c).get<double>();
      EXPECT_GT(rms, 0.0) << code << " " << c;
      EXPECT_GT(band.at("zero_crossing_rate_hz").at(code).at(c).get<double>(), 0.0);
      // Rice: the level exceeded with p = 0.01 in 10 s, sigma sqrt(2 ln(N0 T / -ln(1 - p))).
      const double n0 = band.at("zero_crossing_rate_hz").at(code).at(c).get<double>();
      EXPECT_NEAR(band.at("exceedance").at("level").at(code).at(c).get<double>(),
                  rms * std::sqrt(2.0 * std::log(n0 * 10.0 / -std::log1p(-0.01))), 1e-9 * rms);
    }
    // q alpha is q times alpha, coordinate by coordinate.
    EXPECT_NEAR(band.at("rms").at(code).at("q_alpha").get<double>(),
                band.at("dynamic_pressure_pa").get<double>() * band.at("rms").at(code).at("alpha").get<double>(),
                1e-9 * band.at("rms").at(code).at("q_alpha").get<double>());
  }
  EXPECT_EQ(r.at("units").at("q_alpha"), "Pa rad");
  EXPECT_DOUBLE_EQ(band.at("ratios").at("rms").at("PWLG").at("eta1").get<double>(), 1.0);
  EXPECT_TRUE(band.at("check").at("agrees").get<bool>());
  EXPECT_EQ(band.at("adequacy").at("rows").size(), 5u);
  EXPECT_EQ(band.at("frequency_hz").size(), 600u);
  EXPECT_EQ(band.at("psd").at("PWLG").at("eta1").size(), 600u);
}

TEST(TurbulenceResponseJob, SigmaAndScaleAsTablesAgainstAltitude) {
  // A table evaluated at the band's altitude (10.2 km at 70 s) equals the constant there.
  json table = small_turbulence_job();
  table["spectrum"]["sigma_mps"] = {{"altitude_m", {0, 10200, 20000}}, {"values", {1.0, 2.0, 3.0}}};
  table["spectrum"]["scale_m"] = {{"altitude_m", {0, 20400}}, {"values", {200, 400}}};
  table["verify"] = false;
  json constant = small_turbulence_job();
  constant["verify"] = false;
  const json a = run_job(table), b = run_job(constant);
  EXPECT_DOUBLE_EQ(a.at("bands")[0].at("spectrum").at("sigma_mps").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(a.at("bands")[0].at("spectrum").at("scale_m").get<double>(), 300.0);
  EXPECT_EQ(a.at("bands")[0].at("rms"), b.at("bands")[0].at("rms"));
}

TEST(TurbulenceResponseJob, PlotsAndCsvTables) {
  json job = small_turbulence_job();
  job["verify"] = false;
  job["output_stride"] = 5;
  const json r = run_job(job);
  const auto plots = plots::plots_for(job, r);
  ASSERT_EQ(plots.size(), 15u);  // |H|, PSD and exceedance for 5 coordinates
  for (const auto& p : plots) {
    const auto svg = plots::render_plot(job, r, p.name);
    ASSERT_TRUE(svg.has_value()) << p.name;
    EXPECT_NE(svg->find("data-label=\"PWLG"), std::string::npos) << p.name;
  }
  EXPECT_FALSE(plots::render_plot(job, r, "h_eta9_70s").has_value());
  EXPECT_EQ(csv_tables(r), (std::vector<std::string>{"statistics", "adequacy", "spectra"}));
  const auto stats = render_csv(r, "statistics");
  ASSERT_TRUE(stats.has_value());
  EXPECT_EQ(std::count(stats->begin(), stats->end(), '\n'), 1 + 3 * 5);
  const auto spectra = render_csv(r, "spectra");
  ASSERT_TRUE(spectra.has_value());
  EXPECT_EQ(std::count(spectra->begin(), spectra->end(), '\n'), 1 + 120);  // every 5th of 600
}

TEST(TurbulenceResponseJob, BadInputNamesTheField) {
  json j = small_turbulence_job();
  j["coordinates"] = {"eta1", "eta7"};
  auto p = problem_of(j);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/coordinates/1");

  j = small_turbulence_job();
  j["spectrum"]["sigma_mps"] = {{"altitude_m", {0, 5000}}, {"values", {1.0, 2.0}}};
  p = problem_of(j);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/spectrum/sigma_mps/altitude_m");

  j = small_turbulence_job();
  j["aero"] = {"II", "PP"};
  EXPECT_EQ(problem_of(j).pointer, "/reference");

  j = small_turbulence_job();
  j["frequency_hz"]["to"] = 0.001;
  EXPECT_EQ(problem_of(j).pointer, "/frequency_hz/to");

  j = small_turbulence_job();
  j["flight_times_s"] = {65};
  p = problem_of(j);
  EXPECT_EQ(p.status, 422);  // unknown-band: a value outside the vehicle's bands
  EXPECT_EQ(p.pointer, "/flight_times_s/0");

  j = small_turbulence_job();
  j["spectrum"]["form"] = "kaimal";
  p = problem_of(j);  // the schema's
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer.rfind("/spectrum", 0), 0u) << p.pointer;
  j = small_turbulence_job();
  j["spectrum"]["scale_m"] = -3;
  p = problem_of(j);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer.rfind("/spectrum", 0), 0u) << p.pointer;
}

}  // namespace
}  // namespace aeroresp::api
