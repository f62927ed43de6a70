// Job kind lifting_surface: the smallest job, steady coefficients
// against the closed form, model modes against rigid ones, plots, CSV and bad input.
#include "api/jobs/lifting_surface/lifting_surface_job.hpp"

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

json smallest_job() {
  return json::parse(R"({"kind": "lifting_surface", "planform": {"root_chord_m": 1, "tip_chord_m": 1, "semispan_m": 1, "sweep_le_deg": 0},
                         "mach": 1.5, "reduced_frequencies": [0, 0.1, 0.3], "modes": "rigid"})");
}

// Rectangular wing, beta A = 2.24: C_La = (4/beta)(1 - 1/(2 beta A)) = 2.7777 per rad.
TEST(LiftingSurfaceJob, SmallestJobOfTheIssueRunsAndMatchesTheClosedForm) {
  const json result = run_job(smallest_job());
  EXPECT_NO_THROW(validate_against_schema(result, "schemas/lifting_surface.result.schema.json"));
  const double beta = std::sqrt(1.25), exact = 4.0 / beta * (1.0 - 1.0 / (2.0 * beta * 2.0));
  EXPECT_NEAR(result.at("steady").at("cl_alpha_per_rad").get<double>() / exact, 1.0, 0.015);
  EXPECT_NEAR(result.at("convergence").at("extrapolated").at("cl_alpha_per_rad").get<double>() / exact, 1.0, 0.003);
  // The coarser levels are farther off: the convergence is shown, not assumed.
  const json& levels = result.at("convergence").at("levels");
  ASSERT_EQ(levels.size(), 3u);
  for (std::size_t i = 1; i < levels.size(); ++i) {
    EXPECT_LT(std::abs(levels[i].at("cl_alpha_per_rad").get<double>() - exact),
              std::abs(levels[i - 1].at("cl_alpha_per_rad").get<double>() - exact));
  }
  // Steady: Q of the pitch is the lift; the span load integrates to it (both halves).
  double lift = 0.0;
  for (const json& s : result.at("span_load")) lift += s.at("ccl_per_rad").get<double>() * result.at("grid").at("dy_m").get<double>();
  EXPECT_NEAR(2.0 * lift / 2.0, result.at("steady").at("cl_alpha_per_rad").get<double>(), 1e-9);
  EXPECT_EQ(result.at("planform").at("leading_edge"), "supersonic");
  EXPECT_EQ(result.at("generalized_forces").size(), 3u);
  EXPECT_FALSE(result.at("generalized_forces")[0].contains("A_real"));  // A is singular at k = 0
  EXPECT_TRUE(result.at("generalized_forces")[1].contains("A_real"));
}

TEST(LiftingSurfaceJob, PlotsAndTablesRender) {
  const json job = smallest_job();
  const json result = run_job(job);
  const auto plots = plots::plots_for(job, result);
  ASSERT_EQ(plots.size(), 4u);  // pressure jump of plunge and pitch, span load, Q(k)
  for (const auto& p : plots) {
    const auto svg = plots::render_plot(job, result, p.name);
    ASSERT_TRUE(svg.has_value()) << p.name;
    EXPECT_NE(svg->find("<svg"), std::string::npos);
    EXPECT_NE(svg->find("class=\"series\""), std::string::npos) << p.name;
  }
  const std::vector<std::string> tables = csv_tables(result);
  EXPECT_EQ(tables, (std::vector<std::string>{"span_load", "generalized_forces", "convergence", "pressure_jump"}));
  const auto forces = render_csv(result, "generalized_forces");
  ASSERT_TRUE(forces.has_value());
  EXPECT_EQ(std::count(forces->begin(), forces->end(), '\n'), 1 + 3 * 4);  // header, 3 k x 2 x 2
}

// The catalog model's rigid pitch (eq. 1: w = x - x_ea0 - d) is the rigid pitch about
// x_ea0 + d: its Q entry from the model's modes equals the rigid job's about that axis.
TEST(LiftingSurfaceJob, ModelPitchModeEqualsRigidPitchAboutThePitchAxis) {
  json model = json::parse(R"({"kind": "lifting_surface", "model": {"catalog": "sws-1-98"}, "mach": 1.58,
                               "reduced_frequencies": [0.2], "modes": "model", "boxes": 12})");
  const json with_model = run_job(model);
  ASSERT_EQ(with_model.at("modes"), json::array({"bending1", "torsion1", "pitch"}));
  json rigid = model;
  rigid["modes"] = "rigid";
  rigid["pitch_axis_m"] = 0.4 * 0.254 + 0.061722;
  rigid["reference_semichord_m"] = with_model.at("reference_semichord_m");
  const json with_rigid = run_job(rigid);
  for (const char* part : {"Q_real", "Q_imag"}) {
    const double a = with_model.at("generalized_forces")[0].at(part)[2][2].get<double>();
    const double b = with_rigid.at("generalized_forces")[0].at(part)[1][1].get<double>();
    EXPECT_NEAR(a, b, 1e-3 * std::abs(b)) << part;  // catalog d rounds 2.4334 in to 0.061722 m
  }
  EXPECT_EQ(with_model.at("planform").at("leading_edge"), "supersonic");  // beta tan = 1.22 / 1.1
  EXPECT_NEAR(with_model.at("reference_semichord_m").get<double>(), 0.079375, 1e-9);
}

TEST(LiftingSurfaceJob, RejectsBadInputWithPointers) {
  json job = smallest_job();
  job["mach"] = 0.9;
  Problem p = testing::problem_of(job);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/mach");
  job = smallest_job();
  job["modes"] = "model";
  EXPECT_EQ(testing::problem_of(job).pointer, "/modes");
  job = smallest_job();
  job["planform"]["semispan_m"] = -1.0;
  EXPECT_EQ(testing::problem_of(job).pointer, "/planform/semispan_m");
  job = smallest_job();
  job["planform"]["sweep_le_deg"] = 80.0;  // TrapezoidalPlanform::validate's rule, at the field
  EXPECT_EQ(testing::problem_of(job).pointer, "/planform/sweep_le_deg");
  job = smallest_job();
  job["planform"]["tip_chord_m"] = -0.5;
  EXPECT_EQ(testing::problem_of(job).pointer, "/planform/tip_chord_m");
  job = smallest_job();
  job["reduced_frequencies"] = json::array({-0.1});
  EXPECT_EQ(testing::problem_of(job).status, 422);
  job = smallest_job();
  job["mach"] = 1.0001;
  job["boxes"] = 200;
  EXPECT_EQ(testing::problem_of(job).pointer, "/boxes");
  json unknown = json::parse(R"({"kind": "lifting_surface", "model": {"catalog": "sws-9"}, "mach": 2, "reduced_frequencies": [0]})");
  p = testing::problem_of(unknown);
  EXPECT_EQ(p.status, 404);
  EXPECT_EQ(p.pointer, "/model/catalog");
}

}  // namespace
}  // namespace aeroresp::api
