// The p-k solver's Newton tracking of branches (PkOptions::newton_tracking): a tracked sweep
// must give the branches of the eigen-solve-only sweep, with the compile-time sizes (n = 2, 3,
// 4) and the dynamic-size path (n = 6); it must fall back to the eigen-solve where tracking
// cannot be trusted (a root turning aperiodic, rejected correlation) and, where it can, replace
// the eigen-solves.
#include "core/flutter/pk_method.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/flutter/assumed_modes.hpp"
#include "core/flutter/swept_surface.hpp"
#include "core/flutter/typical_section.hpp"
#include "tests/core/flutter/flutter_test_models.hpp"

namespace aeroresp::flutter {
namespace {

using test_models::hodges_pierce_section;
using test_models::sws1_four_mode_model;

std::vector<double> pk_speeds(double from, double to, int count) {
  std::vector<double> u;
  for (int i = 0; i < count; ++i) u.push_back(from + (to - from) * i / (count - 1));
  return u;
}

PkOptions eigen_solve_only() {
  PkOptions o;
  o.newton_tracking = false;
  return o;
}

// Both sweeps solve f(k) = Im p b/U - k = 0 from the same first k with the same root there
// (Newton converges to the eigenvalue to rounding). A speed whose first k is already within the
// 1e-6 stopping test keeps it, and that k is extrapolated from the branch's last speeds, so the
// rounding differences are carried along and may grow, but only up to the stopping test (a
// larger one triggers a k step): the sweeps agree to the solver's tolerance, a thousand times
// less than a branch taking another root would move them. `tolerance` is relative to the
// sweep's highest frequency (for g, 2 Re p / Im p, scaled by that over the point's frequency).
constexpr double kSolverTolerance = 1e-6;  // PkOptions::reduced_frequency_tolerance

void expect_same_branches(const FlutterSolution& tracked, const FlutterSolution& reference, double tolerance) {
  ASSERT_EQ(tracked.branches.size(), reference.branches.size());
  double scale = 0.0;  // the sweep's highest frequency (aperiodic roots have none of their own)
  for (const auto& branch : reference.branches)
    for (const auto& p : branch.points) scale = std::max(scale, p.frequency_rad_s);
  for (std::size_t j = 0; j < reference.branches.size(); ++j) {
    const auto& a = tracked.branches[j].points;
    const auto& e = reference.branches[j].points;
    ASSERT_EQ(a.size(), e.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
      EXPECT_EQ(a[i].converged, e[i].converged) << "branch " << j << " at " << e[i].speed_mps;
      EXPECT_NEAR(a[i].frequency_rad_s, e[i].frequency_rad_s, tolerance * scale) << "branch " << j << " at " << e[i].speed_mps;
      EXPECT_NEAR(a[i].damping_g, e[i].damping_g, tolerance * std::max(1.0, std::abs(e[i].damping_g)) * scale / std::max(e[i].frequency_rad_s, 1e-3 * scale))
          << "branch " << j << " at " << e[i].speed_mps;
    }
  }
  ASSERT_EQ(tracked.crossings.size(), reference.crossings.size());
  for (std::size_t c = 0; c < reference.crossings.size(); ++c) {
    const FlutterCrossing &a = tracked.crossings[c], &e = reference.crossings[c];
    EXPECT_EQ(a.mode, e.mode);
    EXPECT_EQ(a.becomes_unstable, e.becomes_unstable);
    EXPECT_NEAR(a.speed_mps, e.speed_mps, 1e2 * tolerance * e.speed_mps) << c;
    EXPECT_NEAR(a.frequency_rad_s, e.frequency_rad_s, 1e2 * tolerance * e.frequency_rad_s) << c;
  }
}

TEST(PkNewtonTracking, FourModeSurfaceGivesTheEigenSolveBranchesWithoutEigenSolves) {
  // Supersonic, every branch stays oscillatory; Theodorsen, one branch is a heavily damped
  // aperiodic root (Im p = 0) from ~390 m/s on, which is not tracked (see the next test).
  struct Case {
    AerodynamicTheory theory;
    double mach, minimum_tracked_fraction, maximum_eigen_solve_ratio;
  };
  for (const Case& c : {Case{AerodynamicTheory::Supersonic, 2.0, 0.95, 0.05}, Case{AerodynamicTheory::Theodorsen, 0.0, 0.75, 0.4}}) {
    const AerodynamicTheory theory = c.theory;
    const double mach = c.mach;
    SCOPED_TRACE(static_cast<int>(theory));
    const FlutterModel model = sws1_four_mode_model(theory);
    const std::vector<double> us = pk_speeds(150.0, 900.0, 200);
    PkStatistics tracked_stats, reference_stats;
    const FlutterSolution tracked = solve_pk(model, {0.9, mach}, us, {}, tracked_stats);
    const FlutterSolution reference = solve_pk(model, {0.9, mach}, us, eigen_solve_only(), reference_stats);
    expect_same_branches(tracked, reference, kSolverTolerance);
    EXPECT_FALSE(tracked.crossings.empty());
    EXPECT_EQ(reference_stats.tracked, 0);
    EXPECT_EQ(tracked_stats.solutions, 4 * 200);
    // Every solution past the first speed of a branch is a candidate for tracking.
    EXPECT_GE(tracked_stats.tracked, c.minimum_tracked_fraction * tracked_stats.solutions);
    EXPECT_LT(tracked_stats.eigen_solves, c.maximum_eigen_solve_ratio * reference_stats.eigen_solves);
  }
}

TEST(PkNewtonTracking, TypicalSectionFallsBackWhereTheRootTurnsAperiodic) {
  // Past the closed-form divergence speed sqrt(mu r^2/(1 + 2a)) = 2.83 b omega_alpha the plunge
  // root lies on the real axis: there is no complex root to track (the conjugate is as near as
  // the root), so those speeds take the eigen-solve, and the divergence onset is the same.
  const TypicalSection s = hodges_pierce_section();
  const double scale = s.semichord_m * s.pitch_frequency_rad_s;
  const std::vector<double> us = pk_speeds(0.05 * scale, 3.2 * scale, 316);
  PkStatistics stats;
  const FlutterSolution tracked = solve_pk(typical_section_model(s), s.condition(), us, {}, stats);
  const FlutterSolution reference = solve_pk(typical_section_model(s), s.condition(), us, eigen_solve_only());
  expect_same_branches(tracked, reference, kSolverTolerance);
  EXPECT_GT(stats.fallback_not_converged, 0);
  EXPECT_GE(stats.tracked, 0.8 * stats.solutions);
  bool divergence = false;
  for (const FlutterCrossing& c : tracked.crossings) divergence |= c.becomes_unstable && c.frequency_ratio < 1e-2;
  EXPECT_TRUE(divergence);
}

TEST(PkNewtonTracking, SupersonicTypicalSectionGivesTheEigenSolveBranches) {
  TypicalSection s;  // the seed's section (App. I), Garrick & Rubinow coefficients at M = 2
  s.elastic_axis_a = -0.2;
  s.center_of_gravity_x_alpha = 0.2;
  s.radius_of_gyration_squared = 0.25;
  s.mass_ratio_mu = 30.0;
  s.frequency_ratio_sigma = 0.8;
  s.theory = AerodynamicTheory::Supersonic;
  const double scale = s.semichord_m * s.pitch_frequency_rad_s;
  const std::vector<double> us = pk_speeds(0.5 * scale, 12.0 * scale, 200);
  const FlutterSolution tracked = solve_pk(typical_section_model(s), s.condition(2.0), us);
  const FlutterSolution reference = solve_pk(typical_section_model(s), s.condition(2.0), us, eigen_solve_only());
  expect_same_branches(tracked, reference, kSolverTolerance);
  EXPECT_NE(tracked.first_flutter(), nullptr);
}

TEST(PkNewtonTracking, ThreeCoordinateSectionGivesTheEigenSolveBranches) {
  // n = 3: the Hodges & Pierce section carrying a store on a plunge spring (a third mass,
  // coupled by its spring only, no air load), tuned between the section's two frequencies.
  const TypicalSection s = hodges_pierce_section();
  const FlutterModel section = typical_section_model(s);
  FlutterModel model = section;
  const double store_mass = 0.1 * section.mass(0, 0), store_stiffness = store_mass * std::pow(0.7 * s.pitch_frequency_rad_s, 2);
  model.mass = Eigen::MatrixXd::Zero(3, 3);
  model.mass.topLeftCorner(2, 2) = section.mass;
  model.mass(2, 2) = store_mass;
  model.stiffness = Eigen::MatrixXd::Zero(3, 3);
  model.stiffness.topLeftCorner(2, 2) = section.stiffness;
  model.stiffness(0, 0) += store_stiffness;
  model.stiffness(2, 2) = store_stiffness;
  model.stiffness(0, 2) = model.stiffness(2, 0) = -store_stiffness;
  model.structural_damping_g = Eigen::VectorXd::Zero(3);
  model.coordinate_names = {"h", "alpha", "store"};
  model.aerodynamic_matrix = [a = section.aerodynamic_matrix](double k, double mach) {
    Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(3, 3);
    out.topLeftCorner(2, 2) = a(k, mach);
    return out;
  };
  const double scale = s.semichord_m * s.pitch_frequency_rad_s;
  const std::vector<double> us = pk_speeds(0.05 * scale, 2.6 * scale, 256);
  PkStatistics stats;
  const FlutterSolution tracked = solve_pk(model, s.condition(), us, {}, stats);
  const FlutterSolution reference = solve_pk(model, s.condition(), us, eigen_solve_only());
  expect_same_branches(tracked, reference, kSolverTolerance);
  EXPECT_NE(tracked.first_flutter(), nullptr);
  EXPECT_GE(stats.tracked, 0.9 * stats.solutions);
}

TEST(PkNewtonTracking, DynamicSizeSixModeWingGivesTheEigenSolveBranches) {
  // n = 6 takes the dynamic-size algebra: the Goland wing, three bending and three torsion
  // modes, Theodorsen strips.
  const SweptSurface w = test_models::goland_wing();
  const AssumedModes modes(w.semispan_m, {3, 3, false});
  const FlutterModel model =
      swept_surface_model(w, modes, rayleigh_ritz_stiffness(w.beam(), modes), Eigen::VectorXd::Zero(6), 1.0, {});
  ASSERT_EQ(model.size(), 6);
  const std::vector<double> us = pk_speeds(60.0, 200.0, 141);
  PkStatistics stats;
  const FlutterSolution tracked = solve_pk(model, {1.225, 0.0}, us, {}, stats);
  const FlutterSolution reference = solve_pk(model, {1.225, 0.0}, us, eigen_solve_only());
  expect_same_branches(tracked, reference, kSolverTolerance);
  EXPECT_NE(tracked.first_flutter(), nullptr);
  EXPECT_GE(stats.tracked, 0.9 * stats.solutions);
}

TEST(PkNewtonTracking, RejectedTrackingRedoesTheSpeedAsTheEigenSolveOnlyPath) {
  // A correlation threshold no shape change can meet rejects every tracked root: each such
  // speed is redone by the eigen-solve from the same start, so the sweep is the eigen-solve
  // sweep exactly (nothing of the rejected attempt is kept).
  const FlutterModel model = sws1_four_mode_model(AerodynamicTheory::Supersonic);
  const std::vector<double> us = pk_speeds(150.0, 900.0, 60);
  PkOptions strict;
  strict.tracking_minimum_mac = 1.0;
  PkStatistics stats;
  const FlutterSolution rejected = solve_pk(model, {0.9, 1.8}, us, strict, stats);
  const FlutterSolution reference = solve_pk(model, {0.9, 1.8}, us, eigen_solve_only());
  EXPECT_GT(stats.fallback_low_correlation, 0.9 * stats.solutions);
  expect_same_branches(rejected, reference, 0.0);
}

TEST(PkNewtonTracking, VeeringRootsOfTwoModeSws1GiveTheEigenSolveBranches) {
  // The two-mode SWS-1 case whose torsion branch was drawn onto the bending root (cross-flow
  // Mach 1.17; swept_surface_test PkKeepsBothModesOfSws1AtCrossFlowMach117): coarse 10 m/s
  // steps and roots that veer, where tracking must not pick a different root than the
  // eigen-solve does.
  const FlutterModel model = test_models::sws1_two_mode_supersonic_model();
  const std::vector<double> us = pk_speeds(50.0, 1500.0, 146);
  const FlutterSolution tracked = solve_pk(model, {0.925, 1.6}, us);
  const FlutterSolution reference = solve_pk(model, {0.925, 1.6}, us, eigen_solve_only());
  expect_same_branches(tracked, reference, kSolverTolerance);
}

TEST(PkNewtonTracking, RejectsAnInvalidCorrelationThreshold) {
  const TypicalSection s = hodges_pierce_section();
  PkOptions o;
  o.tracking_minimum_mac = 1.5;
  EXPECT_THROW(solve_pk(typical_section_model(s), s.condition(), {1.0, 2.0}, o), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::flutter
