#include "core/flutter/flutter_solution.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace aeroresp::flutter {
namespace {

FlutterBranch branch_with(int mode, const std::vector<std::pair<double, double>>& speed_and_g) {
  FlutterBranch b;
  b.mode = mode;
  for (auto [u, g] : speed_and_g) {
    FlutterPoint p;
    p.speed_mps = u;
    p.damping_g = g;
    p.frequency_rad_s = 10.0 + u;  // linear in speed, so its interpolation is exact
    p.reduced_frequency = 1.0 / u;
    p.speed_ratio = u / 2.0;
    p.frequency_ratio = p.frequency_rad_s / 5.0;
    b.points.push_back(p);
  }
  return b;
}

TEST(FlutterCrossings, FindsEveryZeroOfEveryBranchWithItsDirection) {
  // Branch 0 goes unstable at 15, restabilizes at 32.5 and goes unstable again at 52.5 (a
  // "bucket", seed Figs. 10-13); branch 1 goes unstable once at 25; branch 2 never does.
  const std::vector<FlutterBranch> branches = {
      branch_with(0, {{10, -0.1}, {20, 0.1}, {30, 0.05}, {40, -0.15}, {50, -0.01}, {60, 0.03}}),
      branch_with(1, {{10, -0.3}, {20, -0.1}, {30, 0.1}}),
      branch_with(2, {{10, -0.3}, {20, -0.2}, {30, -0.1}}),
  };
  const auto crossings = find_crossings(branches);
  ASSERT_EQ(crossings.size(), 4u);
  EXPECT_EQ(crossings[0].mode, 0);
  EXPECT_DOUBLE_EQ(crossings[0].speed_mps, 15.0);
  EXPECT_TRUE(crossings[0].becomes_unstable);
  EXPECT_DOUBLE_EQ(crossings[0].frequency_rad_s, 25.0);
  EXPECT_DOUBLE_EQ(crossings[0].speed_ratio, 7.5);
  EXPECT_EQ(crossings[1].mode, 1);
  EXPECT_DOUBLE_EQ(crossings[1].speed_mps, 25.0);
  EXPECT_TRUE(crossings[1].becomes_unstable);
  EXPECT_EQ(crossings[2].mode, 0);
  EXPECT_DOUBLE_EQ(crossings[2].speed_mps, 32.5);
  EXPECT_FALSE(crossings[2].becomes_unstable);
  EXPECT_EQ(crossings[3].mode, 0);
  EXPECT_DOUBLE_EQ(crossings[3].speed_mps, 52.5);
  EXPECT_TRUE(crossings[3].becomes_unstable);

  FlutterSolution s;
  s.branches = branches;
  s.crossings = crossings;
  ASSERT_NE(s.first_flutter(), nullptr);
  EXPECT_DOUBLE_EQ(s.first_flutter()->speed_mps, 15.0);
}

TEST(FlutterCrossings, DirectionFollowsSpeedNotListOrder) {
  // A V-g branch listed by descending k runs to higher speeds; listed the other way the same
  // zero is still an onset.
  const auto up = find_crossings({branch_with(0, {{10, -0.1}, {20, 0.1}})});
  const auto reversed = find_crossings({branch_with(0, {{20, 0.1}, {10, -0.1}})});
  ASSERT_EQ(up.size(), 1u);
  ASSERT_EQ(reversed.size(), 1u);
  EXPECT_TRUE(up[0].becomes_unstable);
  EXPECT_TRUE(reversed[0].becomes_unstable);
  EXPECT_DOUBLE_EQ(reversed[0].speed_mps, 15.0);
}

TEST(FlutterCrossings, AVgBranchThatFoldsInSpeedAtItsZeroIsStillAnOnset) {
  // The k method's coalescence branch of SWS-3d-87 under the lifting surface (M 1.935), points
  // in descending k: omega falls faster than k near the zero, so the speed has a minimum there
  // and the first point with g > 0 lies 0.06 m/s below the interpolated zero, while the
  // unstable side runs on to higher speeds (p-k: onset at 661.0 m/s). Judged by the adjacent
  // point alone it was taken for a restabilization and the k method reported no flutter.
  const auto fold = find_crossings({branch_with(
      0, {{665.2, -0.0618}, {664.2, -0.0477}, {662.6, -0.0275}, {661.0, 0.0010}, {661.0, 0.0390}, {664.5, 0.0843},
          {672.2, 0.1327}, {683.8, 0.1805}})});
  ASSERT_EQ(fold.size(), 1u);
  EXPECT_NEAR(fold[0].speed_mps, 661.06, 0.01);
  EXPECT_TRUE(fold[0].becomes_unstable);
  // The mirror image (the unstable side folding back to lower speeds) restabilizes.
  const auto back = find_crossings({branch_with(
      0, {{683.8, 0.1805}, {672.2, 0.1327}, {664.5, 0.0843}, {661.0, 0.0390}, {661.0, 0.0010}, {662.6, -0.0275},
          {664.2, -0.0477}})});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].becomes_unstable);  // the same curve listed the other way: still an onset
  const auto recovery = find_crossings({branch_with(
      0, {{700.0, -0.0618}, {680.0, -0.0275}, {681.0, 0.0010}, {660.0, 0.0390}, {640.0, 0.0843}})});
  ASSERT_EQ(recovery.size(), 1u);
  EXPECT_FALSE(recovery[0].becomes_unstable);  // g > 0 lies at lower speeds: a restabilization
}

TEST(FlutterCrossings, ZeroDampingEverywhereHasNoCrossingAndAZeroAtAPointCountsOnce) {
  EXPECT_TRUE(find_crossings({branch_with(0, {{10, 0.0}, {20, 0.0}, {30, 0.0}})}).empty());
  const auto once = find_crossings({branch_with(0, {{10, -0.1}, {20, 0.0}, {30, 0.1}})});
  ASSERT_EQ(once.size(), 1u);
  EXPECT_DOUBLE_EQ(once[0].speed_mps, 20.0);
  FlutterSolution none;
  EXPECT_EQ(none.first_flutter(), nullptr);
}

TEST(ModeMatching, ModalAssuranceIgnoresComplexScaleAndSeesOrthogonality) {
  Eigen::VectorXcd a(3), b(3);
  a << 1.0, std::complex<double>(0.5, 0.2), -0.3;
  b = std::complex<double>(-2.0, 3.0) * a;
  EXPECT_NEAR(modal_assurance(a, b), 1.0, 1e-14);
  Eigen::VectorXcd e1 = Eigen::VectorXcd::Unit(3, 0), e2 = Eigen::VectorXcd::Unit(3, 1);
  EXPECT_EQ(modal_assurance(e1, e2), 0.0);
}

TEST(ModeMatching, RecoversAPermutationOfPerturbedVectors) {
  std::vector<Eigen::VectorXcd> previous, current;
  for (int j = 0; j < 4; ++j) previous.push_back(Eigen::VectorXcd::Unit(4, j) + 0.2 * Eigen::VectorXcd::Ones(4));
  const std::vector<int> permutation = {2, 0, 3, 1};  // previous[j] continues as current[permutation[j]]
  current.resize(4);
  for (int j = 0; j < 4; ++j)
    current[permutation[j]] = std::complex<double>(0.0, 1.5) * previous[j] + 0.05 * Eigen::VectorXcd::Unit(4, (j + 1) % 4);
  EXPECT_EQ(match_modes(previous, current), permutation);
  EXPECT_THROW(match_modes(previous, {current[0]}), std::invalid_argument);
}

TEST(FlutterModel, ValidateRejectsInconsistentModels) {
  FlutterModel m;
  m.mass = Eigen::MatrixXd::Identity(2, 2);
  m.stiffness = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(m.validate(), std::invalid_argument);  // no aerodynamic matrix
  m.aerodynamic_matrix = [](double, double) { return Eigen::MatrixXcd::Zero(2, 2); };
  EXPECT_NO_THROW(m.validate());
  m.mass(0, 0) = -1.0;
  EXPECT_THROW(m.validate(), std::invalid_argument);  // not positive definite
  m.mass(0, 0) = 1.0;
  m.structural_damping_g = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(m.validate(), std::invalid_argument);
  m.structural_damping_g.resize(0);
  m.reference_semichord_m = 0.0;
  EXPECT_THROW(m.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::flutter
