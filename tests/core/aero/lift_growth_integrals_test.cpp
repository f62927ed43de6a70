#include "core/aero/lift_growth_integrals.hpp"
#include "core/numerics/gauss_legendre.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <cmath>

#include "core/aero/indicial_lift.hpp"
#include "core/numerics/adaptive_quadrature.hpp"

namespace aeroresp::aero {
namespace {

double reference(double gamma, double alpha, int power) {
  return numerics::integrate_adaptive(
             [&](double y) { return (1.0 - indicial_lift(y)) / std::pow(1.0 + alpha * y, power); }, 0.0, gamma, 1e-16,
             1e-14)
      .value;
}

TEST(LiftGrowthIntegrals, MatchAdaptiveQuadratureOfTheirDefinitions) {  // (II-19), (II-26), (II-37)
  for (double alpha : {0.05, 0.4, 0.76, 2.5}) {
    const LiftGrowthIntegrals k(alpha);
    for (double gamma : {0.01, 0.3, 1.0, 4.6, 17.0, 80.0}) {
      const auto v = k.at(gamma);
      EXPECT_NEAR(v.g, reference(gamma, alpha, 3), 1e-13) << alpha << " " << gamma;
      EXPECT_NEAR(v.h, reference(gamma, alpha, 4), 1e-13);
      EXPECT_NEAR(v.i, reference(gamma, alpha, 5), 1e-13);
    }
  }
}

TEST(LiftGrowthIntegrals, LimitAndOrdering) {
  const LiftGrowthIntegrals k(0.4);
  const auto inf = k.at_infinity();
  EXPECT_NEAR(inf.g, k.at(200.0).g, 1e-15);
  // (1 + a y)^-p decreases with p, and 1 - f0 > 0 for small y, so G > H > I > 0 there.
  const auto v = k.at(2.0);
  EXPECT_GT(v.g, v.h);
  EXPECT_GT(v.h, v.i);
  EXPECT_GT(v.i, 0.0);
  // Small-gamma limit: G ~ (1 - f0(0)) gamma = gamma / 2.
  EXPECT_NEAR(k.at(1e-4).g, 0.5e-4, 1e-8);
}

TEST(LiftGrowthIntegrals, RunningSumEqualsDirectIntegral) {
  const LiftGrowthIntegrals k(0.76);
  RunningGrowthIntegrals running(k);
  GrowthIntegralValues last;
  for (int i = 0; i <= 1000; ++i) last = running.advance_to(0.47 * i);
  const auto direct = k.at(470.0);
  EXPECT_NEAR(last.g, direct.g, 1e-13);
  EXPECT_NEAR(last.i, direct.i, 1e-13);
  EXPECT_THROW(running.advance_to(1.0), std::logic_error);
}

TEST(LiftGrowthIntegrals, UniformShortIncrementsMatchDirectIntegral) {
  // The shifted-node path (IndicialLiftProgression) that series on uniform grids take.
  for (double alpha : {0.2, 0.43, 1.5}) {
    const LiftGrowthIntegrals k(alpha);
    RunningGrowthIntegrals running(k);
    GrowthIntegralValues last;
    for (int i = 0; i <= 3000; ++i) {
      last = running.advance_to(0.0123 * i);
      if (i % 500 == 0) {
        const auto direct = k.at(0.0123 * i);
        ASSERT_NEAR(last.g, direct.g, 1e-12) << alpha << " " << i;
        ASSERT_NEAR(last.h, direct.h, 1e-12);
        ASSERT_NEAR(last.i, direct.i, 1e-12);
      }
    }
  }
}

TEST(LiftGrowthIntegrals, GaussNodesOfEqualIntervalsCarriedByPhaseMatchDirectIntegral) {
  // A kernel's interior times: the 8 Gauss-Legendre nodes of each of a run of equal intervals,
  // then narrower ones (a refined stretch), then equal again; f0 carried per phase (period 8)
  // and along full panels.
  const auto& rule = numerics::gauss_legendre(8);
  std::vector<double> unit(rule.nodes.begin(), rule.nodes.end());
  std::sort(unit.begin(), unit.end());
  std::vector<double> gamma;
  double a = 0.0;
  for (int j = 0; j < 900; ++j) {
    const double h = j >= 300 && j < 400 ? 0.061 : 0.29;
    for (double x : unit) gamma.push_back(a + 0.5 * h * (1.0 + x));
    a += h;
  }
  for (double alpha : {0.2, 1.5}) {
    const LiftGrowthIntegrals k(alpha);
    RunningGrowthIntegrals running(k, IncrementPattern{8, true});
    for (std::size_t i = 0; i < gamma.size(); ++i) {
      const auto value = running.advance_to(gamma[i]);
      if (i % 397 == 0 || i + 1 == gamma.size()) {
        const auto direct = k.at(gamma[i]);
        ASSERT_NEAR(value.g, direct.g, 1e-12) << alpha << " " << i;
        ASSERT_NEAR(value.h, direct.h, 1e-12);
        ASSERT_NEAR(value.i, direct.i, 1e-12);
      }
    }
  }
}

TEST(LiftGrowthIntegrals, IncrementsOfNearlyEqualWidthKeepTheirNodesWhereTheyAre) {
  // The first increment a part in 1e9 wider than the rest (a grid whose first step is taken
  // from a different sum): widths that compare equal, shifts that do not. A progression
  // stepping by the first width would walk a part in 1e9 per step off the nodes; the nodes
  // stay where they are, so the sum stays the direct integral's (a walking progression misses it
  // by 1.6e-10 here).
  const LiftGrowthIntegrals k(0.43);
  for (const IncrementPattern pattern : {IncrementPattern{}, IncrementPattern{1, true}}) {
    const double w = pattern.full_panels ? 0.21 : 0.0123;
    RunningGrowthIntegrals running(k, pattern);
    GrowthIntegralValues last;
    const double first = w * (1.0 + 9e-10);
    for (int i = 0; i <= 3000; ++i) last = running.advance_to(i == 0 ? 0.0 : first + w * (i - 1));
    const auto direct = k.at(first + w * 2999);
    // 3000 increments against the direct integral's own panels: rounding of a few 1e-12.
    EXPECT_NEAR(last.g, direct.g, 5e-12) << pattern.full_panels;
    EXPECT_NEAR(last.h, direct.h, 5e-12);
    EXPECT_NEAR(last.i, direct.i, 5e-12);
  }
}

// The integrands at the ends of a series' increments, f0 carried: equal to the direct
// evaluation to rounding on a uniform series, on one whose steps change (each change evaluated
// directly, then carried again), and on one whose increments are equal only to a part in 1e9
// (the carried argument would walk away from the one asked for; it is seeded again instead).
TEST(RunningGrowthIntegrand, CarriedIntegrandsAreTheDirectOnes) {
  const LiftGrowthIntegrals k(0.43);
  const auto expect_direct = [&](const std::vector<double>& ys) {
    RunningGrowthIntegrand running(k);
    for (std::size_t j = 0; j < ys.size(); ++j) {
      const auto value = running.at(ys[j]);
      const auto direct = k.integrand(ys[j]);
      ASSERT_NEAR(value.g, direct.g, 1e-13) << j;
      ASSERT_NEAR(value.h, direct.h, 1e-13) << j;
      ASSERT_NEAR(value.i, direct.i, 1e-13) << j;
    }
  };
  std::vector<double> uniform, changing, nearly;
  for (int j = 0; j < 3000; ++j) uniform.push_back(0.017 * j);
  double y = 0.0;
  for (int j = 0; j < 3000; ++j, y += (j / 100) % 2 == 0 ? 0.011 : 0.029) changing.push_back(y);
  for (int j = 0; j < 3000; ++j) nearly.push_back(j == 0 ? 0.0 : 0.021 * (1.0 + 9e-10) + 0.021 * (j - 1));
  expect_direct(uniform);
  expect_direct(changing);
  expect_direct(nearly);
  RunningGrowthIntegrand backwards(k);
  backwards.at(1.0);
  EXPECT_THROW(backwards.at(0.5), std::logic_error);
}

TEST(IndicialLiftProgression, FollowsTheDirectFormula) {
  IndicialLiftProgression p(0.05, 0.037);
  for (int i = 0; i < 3000; ++i) {
    ASSERT_NEAR(p.value(), indicial_lift(0.05 + 0.037 * i), 1e-13) << i;
    p.advance();
  }
}

TEST(LiftGrowthIntegrals, RejectsNonPositiveAlpha) {
  EXPECT_THROW(LiftGrowthIntegrals(0.0), std::invalid_argument);
  EXPECT_THROW(LiftGrowthIntegrals(-0.3), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::aero
