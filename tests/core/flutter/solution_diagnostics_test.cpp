// core/flutter/solution_diagnostics: the k method's grid and the p-k diagnostics.

#include "core/flutter/solution_diagnostics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aeroresp::flutter {
namespace {

FlutterModel two_mode_model() {
  FlutterModel m;
  m.mass = Eigen::Matrix2d::Identity();
  m.stiffness = Eigen::Vector2d(100.0, 2500.0).asDiagonal();  // omega = 10 and 50 rad/s
  m.reference_semichord_m = 0.5;
  return m;
}

TEST(SolutionDiagnostics, KGridSpansTheRangeForAQuarterOfTheLowestTo1p5TheHighestFrequency) {
  const SpeedRange range{100.0, 400.0, 120};
  const auto ks = k_method_reduced_frequencies(two_mode_model(), range);
  ASSERT_EQ(ks.size(), 240u);  // 2 count, within 50..4000
  EXPECT_NEAR(ks.front(), 1.5 * 50.0 * 0.5 / 100.0, 1e-14);
  EXPECT_NEAR(ks.back(), 0.25 * 10.0 * 0.5 / 400.0, 1e-15);
  for (std::size_t i = 1; i < ks.size(); ++i) {
    EXPECT_LT(ks[i], ks[i - 1]);
    // evenly spaced in log k
    if (i > 1) EXPECT_NEAR(std::log(ks[i] / ks[i - 1]), std::log(ks[1] / ks[0]), 1e-12);
  }
  EXPECT_EQ(k_method_reduced_frequencies(two_mode_model(), SpeedRange{100.0, 400.0, 5}).size(), 50u);
  EXPECT_EQ(k_method_reduced_frequencies(two_mode_model(), SpeedRange{100.0, 400.0, 20000}).size(), 4000u);
}

FlutterPoint point(double speed, double omega, double g, bool converged = true) {
  FlutterPoint p;
  p.speed_mps = speed;
  p.frequency_rad_s = omega;
  p.damping_g = g;
  p.converged = converged;
  return p;
}

TEST(SolutionDiagnostics, BranchesThatCoincideAreReportedFromTheFirstCommonSpeedAndUnconvergedPointsCounted) {
  FlutterSolution s;
  s.branches.resize(3);
  for (int b = 0; b < 3; ++b) s.branches[b].mode = b;
  for (int i = 0; i < 5; ++i) {
    const double u = 100.0 + 10.0 * i;
    s.branches[0].points.push_back(point(u, 10.0 + i, -0.01 * i));
    // branch 2 joins branch 0 at the fourth speed (a lost mode)
    s.branches[1].points.push_back(i < 3 ? point(u, 30.0 + i, -0.02) : point(u, 10.0 + i, -0.01 * i, i != 4));
    s.branches[2].points.push_back(point(u, 50.0, -0.03, i != 1));
  }
  const PkDiagnostics d = diagnose_pk(s);
  ASSERT_EQ(d.collapsed.size(), 1u);
  EXPECT_EQ(d.collapsed[0].first_mode, 0);
  EXPECT_EQ(d.collapsed[0].second_mode, 1);
  EXPECT_DOUBLE_EQ(d.collapsed[0].from_speed_mps, 130.0);
  EXPECT_EQ(d.unconverged_points, 2);
}

TEST(SolutionDiagnostics, DistinctBranchesGiveNoWarning) {
  FlutterSolution s;
  s.branches.resize(2);
  s.branches[1].mode = 1;
  for (int i = 0; i < 4; ++i) {
    s.branches[0].points.push_back(point(100.0 + i, 10.0, -0.01));
    s.branches[1].points.push_back(point(100.0 + i, 10.0 * (1.0 + 1e-6), -0.01));  // close, not the same
  }
  const PkDiagnostics d = diagnose_pk(s);
  EXPECT_TRUE(d.collapsed.empty());
  EXPECT_EQ(d.unconverged_points, 0);
}

}  // namespace
}  // namespace aeroresp::flutter
