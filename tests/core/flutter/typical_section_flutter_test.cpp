// The typical section solved by the k (V-g) and p-k methods: published example, closed forms,
// limits, invariances, and agreement of the two methods at the flutter point.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "core/flutter/pk_method.hpp"
#include "core/flutter/typical_section.hpp"
#include "core/flutter/vg_method.hpp"
#include "tests/core/flutter/flutter_test_models.hpp"

namespace aeroresp::flutter {
namespace {

using test_models::hodges_pierce_section;

std::vector<double> descending_k(double from, double to, double ratio = 0.99) {
  std::vector<double> ks;
  for (double k = from; k > to; k *= ratio) ks.push_back(k);
  return ks;
}

std::vector<double> speeds(const TypicalSection& s, double from_ratio, double to_ratio, int count) {
  std::vector<double> us;
  const double scale = s.semichord_m * s.pitch_frequency_rad_s;
  for (int i = 0; i < count; ++i) us.push_back(scale * (from_ratio + (to_ratio - from_ratio) * i / (count - 1)));
  return us;
}

const FlutterCrossing& first_onset(const FlutterSolution& s) {
  const FlutterCrossing* c = s.first_flutter();
  if (!c) throw std::runtime_error("no flutter found");
  return *c;
}

TEST(TypicalSectionFlutter, HodgesPierceSectionAgreesWithAPublishedPMethodSolution) {
  // Reference: the p-method solution of this section (Hodges & Pierce problem 5.7, Peters'
  // finite-state inflow) published as the data files of AeroBeams.jl
  // (test/referenceData/typicalSectionFlutterAndDivergence/{damps,freqs}.txt, b = 0.5 m,
  // omega_theta = 50 rad/s). Its pitch-branch damping changes sign between 52.50 m/s
  // (-5.18e-3) and 53.75 m/s (+1.11e-2), i.e. U/(b omega_theta) = 2.116 at omega/omega_theta
  // = 0.667 by linear interpolation; its divergence root crosses at 70.70 m/s = 2.828 (the
  // closed form sqrt(8) = 2.8284: the data set's scales are confirmed). With Theodorsen's
  // exact C(k) our k and p-k solutions both give 2.184 at 0.649: 3.2 % above the finite-state
  // value (R. T. Jones' two-lag C(k) moves it only to 2.170; see
  // docs/physics/flutter-typical-section.md). The comparison holds to 4 % (speed) and 3 % (frequency).
  const TypicalSection s = hodges_pierce_section();
  const FlutterSolution pk = solve_pk(typical_section_model(s), s.condition(), speeds(s, 0.05, 2.6, 256));
  const FlutterCrossing& f = first_onset(pk);
  EXPECT_NEAR(f.speed_ratio, 2.116, 0.04 * 2.116);
  EXPECT_NEAR(f.frequency_ratio, 0.667, 0.03 * 0.667);
  EXPECT_EQ(f.mode, 1);
}

TEST(TypicalSectionFlutter, KAndPkMethodsAgreeAtTheFlutterPoint) {
  for (const AerodynamicTheory theory : {AerodynamicTheory::Theodorsen, AerodynamicTheory::Supersonic}) {
    TypicalSection s = hodges_pierce_section();
    s.theory = theory;
    double mach = 0.0;
    if (theory == AerodynamicTheory::Supersonic) {
      // The seed's section (App. I: a = -0.2, x_alpha = 0.2, r^2 = 0.25, mu = 30) with
      // sigma = 0.8, which flutters at M = 2 (the Hodges & Pierce section does not).
      s.center_of_gravity_x_alpha = 0.2;
      s.radius_of_gyration_squared = 0.25;
      s.mass_ratio_mu = 30.0;
      s.frequency_ratio_sigma = 0.8;
      mach = 2.0;
    }
    const FlutterModel model = typical_section_model(s);
    const FlutterCrossing vg = first_onset(solve_vg(model, s.condition(mach), descending_k(3.0, 0.02)));
    const double u = vg.speed_ratio;
    const FlutterCrossing pk = first_onset(solve_pk(model, s.condition(mach), speeds(s, 0.05, 1.5 * u, 300)));
    // Both are neutral harmonic solutions of the same determinant at g = 0; only the
    // interpolation between grid points differs.
    EXPECT_NEAR(pk.speed_ratio / vg.speed_ratio, 1.0, 0.01) << static_cast<int>(theory);
    EXPECT_NEAR(pk.frequency_ratio / vg.frequency_ratio, 1.0, 0.01) << static_cast<int>(theory);
    EXPECT_NEAR(pk.reduced_frequency / vg.reduced_frequency, 1.0, 0.02) << static_cast<int>(theory);
  }
}

TEST(TypicalSectionFlutter, PkFindsTheClosedFormDivergenceSpeed) {
  // Steady incompressible lift 2 pi acts at the quarter chord, (1/2 + a) b ahead of the
  // elastic axis; it cancels the pitch spring at U_D/(b omega_alpha) = sqrt(mu r^2 / (1 + 2a)).
  // Past it the plunge branch's root is real and positive: an aperiodic zero of g.
  const TypicalSection s = hodges_pierce_section();
  const double divergence = std::sqrt(s.mass_ratio_mu * s.radius_of_gyration_squared / (1.0 + 2.0 * s.elastic_axis_a));
  const FlutterSolution pk = solve_pk(typical_section_model(s), s.condition(), speeds(s, 0.05, 3.2, 316));
  bool found = false;
  for (const auto& c : pk.crossings) {
    if (c.mode == 0 && c.becomes_unstable) {
      EXPECT_NEAR(c.speed_ratio / divergence, 1.0, 2e-3);
      EXPECT_LT(c.frequency_ratio, 1e-2);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(TypicalSectionFlutter, DimensionlessFlutterSpeedIsInvariantToScale) {
  TypicalSection unit = hodges_pierce_section();
  TypicalSection scaled = unit;
  scaled.semichord_m = 0.37;
  scaled.pitch_frequency_rad_s = 83.0;
  scaled.density_kg_m3 = 0.41;
  const auto ks = descending_k(3.0, 0.05);
  const FlutterCrossing a = first_onset(solve_vg(typical_section_model(unit), unit.condition(), ks));
  const FlutterCrossing b = first_onset(solve_vg(typical_section_model(scaled), scaled.condition(), ks));
  EXPECT_NEAR(b.speed_ratio / a.speed_ratio, 1.0, 1e-9);
  EXPECT_NEAR(b.frequency_ratio / a.frequency_ratio, 1.0, 1e-9);
  EXPECT_NEAR(b.speed_mps / (0.37 * 83.0 * a.speed_ratio), 1.0, 1e-9);
  const FlutterCrossing c = first_onset(solve_pk(typical_section_model(unit), unit.condition(), speeds(unit, 1.5, 2.5, 101)));
  const FlutterCrossing d =
      first_onset(solve_pk(typical_section_model(scaled), scaled.condition(), speeds(scaled, 1.5, 2.5, 101)));
  EXPECT_NEAR(d.speed_ratio / c.speed_ratio, 1.0, 1e-6);
}

// Coupled in-vacuo frequencies of the section, from det(K - w^2 M) = 0 in closed form:
// (r^2 - x^2) W^2 - r^2 (1 + sigma^2) W + r^2 sigma^2 = 0, W = (w/w_alpha)^2.
std::pair<double, double> coupled_frequency_ratios(const TypicalSection& s) {
  const double r2 = s.radius_of_gyration_squared, x = s.center_of_gravity_x_alpha, sg = s.frequency_ratio_sigma;
  const double a = r2 - x * x, b = -r2 * (1.0 + sg * sg), c = r2 * sg * sg;
  const double disc = std::sqrt(b * b - 4.0 * a * c);
  return {std::sqrt((-b - disc) / (2.0 * a)), std::sqrt((-b + disc) / (2.0 * a))};
}

TEST(TypicalSectionFlutter, WithoutAirBothMethodsGiveTheStructuralModes) {
  TypicalSection s = hodges_pierce_section();
  s.structural_damping_g = 0.02;
  FlutterModel model = typical_section_model(s);
  model.aerodynamic_matrix = [](double, double) { return Eigen::MatrixXcd::Zero(2, 2); };
  const auto [w1, w2] = coupled_frequency_ratios(s);
  const FlutterSolution vg = solve_vg(model, s.condition(), {1.0, 0.5, 0.2});
  const FlutterSolution pk = solve_pk(model, s.condition(), speeds(s, 0.5, 2.0, 4));
  for (const FlutterSolution* sol : {&vg, &pk}) {
    ASSERT_EQ(sol->branches.size(), 2u);
    EXPECT_TRUE(sol->crossings.empty());
    // Hysteretic damping g_s: V-g needs g = -g_s more to be neutral, exactly, at
    // omega = omega_s sqrt(1 + g_s^2) (Z = (w_ref/w_s)^2 / (1 + i g_s)); p-k's viscous
    // equivalent gives 2 gamma = -g_s and the damped frequency to O(g_s^2).
    const double stretch = sol == &vg ? std::sqrt(1.0 + 0.02 * 0.02) : 1.0;
    const double tol = sol == &vg ? 1e-12 : 2e-4;
    for (const auto& p : sol->branches[0].points) EXPECT_NEAR(p.frequency_ratio, w1 * stretch, tol);
    for (const auto& p : sol->branches[1].points) EXPECT_NEAR(p.frequency_ratio, w2 * stretch, tol);
    for (const auto& b : sol->branches)
      for (const auto& p : b.points) EXPECT_NEAR(p.damping_g, -0.02, sol == &vg ? 1e-12 : 1e-4);
  }
}

TEST(TypicalSectionFlutter, StructuralDampingIsTheGOfTheUndampedVgDiagram) {
  // The classical use of a V-g diagram: flutter with structural damping g_s is where the
  // undamped branch reaches g = g_s. Solving with g_s in the model must give the same
  // speed (to first order in g_s), and a higher one than without damping.
  TypicalSection s = hodges_pierce_section();
  const auto ks = descending_k(3.0, 0.05, 0.995);
  const FlutterSolution undamped = solve_vg(typical_section_model(s), s.condition(), ks);
  s.structural_damping_g = 0.03;
  const FlutterSolution damped = solve_vg(typical_section_model(s), s.condition(), ks);
  const FlutterCrossing& f = first_onset(damped);
  const auto& branch = undamped.branches[f.mode].points;
  double at_gs = 0.0;
  for (std::size_t j = 1; j < branch.size(); ++j)
    if (branch[j - 1].damping_g < 0.03 && branch[j].damping_g >= 0.03) {
      const double t = (0.03 - branch[j - 1].damping_g) / (branch[j].damping_g - branch[j - 1].damping_g);
      at_gs = branch[j - 1].speed_ratio + t * (branch[j].speed_ratio - branch[j - 1].speed_ratio);
      break;
    }
  EXPECT_NEAR(f.speed_ratio / at_gs, 1.0, 5e-3);
  EXPECT_GT(f.speed_ratio, first_onset(undamped).speed_ratio);
}

TEST(TypicalSectionFlutter, ReportsBothUnstableBranchesOfTwoSections) {
  // Two independent sections in one 4-coordinate model: the solution must follow four
  // branches and report the onset of each section at its own flutter speed.
  TypicalSection first = hodges_pierce_section();
  TypicalSection second = hodges_pierce_section();
  second.mass_ratio_mu = 40.0;
  second.frequency_ratio_sigma = 0.3;
  const FlutterModel m1 = typical_section_model(first), m2 = typical_section_model(second);
  FlutterModel both = m1;
  both.mass = Eigen::MatrixXd::Zero(4, 4);
  both.stiffness = Eigen::MatrixXd::Zero(4, 4);
  both.mass.topLeftCorner(2, 2) = m1.mass;
  both.mass.bottomRightCorner(2, 2) = m2.mass;
  both.stiffness.topLeftCorner(2, 2) = m1.stiffness;
  both.stiffness.bottomRightCorner(2, 2) = m2.stiffness;
  both.structural_damping_g = Eigen::VectorXd::Zero(4);
  both.aerodynamic_matrix = [a1 = m1.aerodynamic_matrix, a2 = m2.aerodynamic_matrix](double k, double mach) {
    Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(4, 4);
    a.topLeftCorner(2, 2) = a1(k, mach);
    a.bottomRightCorner(2, 2) = a2(k, mach);
    return a;
  };
  const auto ks = descending_k(3.0, 0.05);
  const double u1 = first_onset(solve_vg(m1, first.condition(), ks)).speed_ratio;
  const double u2 = first_onset(solve_vg(m2, second.condition(), ks)).speed_ratio;
  ASSERT_GT(std::abs(u2 - u1), 0.2);
  for (const FlutterSolution& sol : {solve_vg(both, first.condition(), ks),
                                     solve_pk(both, first.condition(), speeds(first, 0.05, 1.3 * std::max(u1, u2), 300))}) {
    ASSERT_EQ(sol.branches.size(), 4u);
    int near_first = 0, near_second = 0;
    std::vector<int> modes;
    for (const auto& c : sol.crossings) {
      if (!c.becomes_unstable) continue;
      if (std::abs(c.speed_ratio / u1 - 1.0) < 0.01) ++near_first, modes.push_back(c.mode);
      if (std::abs(c.speed_ratio / u2 - 1.0) < 0.01) ++near_second, modes.push_back(c.mode);
    }
    EXPECT_EQ(near_first, 1);
    EXPECT_EQ(near_second, 1);
    ASSERT_EQ(modes.size(), 2u);
    EXPECT_NE(modes[0], modes[1]);
  }
}

TEST(TypicalSection, RejectsNonPhysicalParameters) {
  TypicalSection s = hodges_pierce_section();
  s.center_of_gravity_x_alpha = 0.5;  // x^2 > r^2: negative inertia about the c.g.
  EXPECT_THROW(typical_section_model(s), std::invalid_argument);
  s = hodges_pierce_section();
  s.mass_ratio_mu = 0.0;
  EXPECT_THROW(typical_section_model(s), std::invalid_argument);
  s = hodges_pierce_section();
  EXPECT_THROW(solve_vg(typical_section_model(s), s.condition(), {}), std::invalid_argument);
  EXPECT_THROW(solve_pk(typical_section_model(s), s.condition(), {-1.0}), std::invalid_argument);
  EXPECT_THROW(solve_vg(typical_section_model(s), {0.0, 0.0}, {0.5}), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::flutter
