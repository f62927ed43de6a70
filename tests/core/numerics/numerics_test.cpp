#include <gtest/gtest.h>

#include <cmath>

#include "core/numerics/adaptive_quadrature.hpp"
#include "core/numerics/cubic_spline.hpp"
#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::numerics {
namespace {

TEST(GaussLegendre, ExactForPolynomialsUpToDegree2nMinus1) {
  for (std::size_t n : {1u, 2u, 5u, 8u, 20u}) {
    const int degree = static_cast<int>(2 * n - 1);
    const double v = integrate_gauss_legendre([&](double x) { return std::pow(x, degree) + std::pow(x, degree - 1); },
                                              0.0, 2.0, n);
    const double exact = std::pow(2.0, degree + 1) / (degree + 1) + (degree >= 1 ? std::pow(2.0, degree) / degree : 0.0);
    EXPECT_NEAR(v, exact, 1e-12 * exact) << n;
  }
  double sum = 0.0;
  for (double w : gauss_legendre(12).weights) sum += w;
  EXPECT_NEAR(sum, 2.0, 1e-14);
}

TEST(AdaptiveQuadrature, IntegratesSmoothAndPeakedFunctions) {
  EXPECT_NEAR(integrate_adaptive([](double x) { return std::exp(-x); }, 0.0, 30.0).value, 1.0 - std::exp(-30.0), 1e-13);
  EXPECT_NEAR(integrate_adaptive([](double x) { return 1.0 / (1e-4 + x * x); }, -1.0, 1.0).value,
              2.0 * std::atan(1.0 / 1e-2) / 1e-2, 1e-8);
}

// The spline of 1 - 2s + s^2/2 - s^3/10 on uneven knots, which not-a-knot ends reproduce.
const std::vector<double> kCubicKnots = {0.0, 0.7, 1.5, 3.0, 3.2, 5.0};
CubicSpline cubic_spline() {
  std::vector<double> y;
  for (double s : kCubicKnots) y.push_back(1.0 - 2.0 * s + 0.5 * s * s - 0.1 * s * s * s);
  return CubicSpline(kCubicKnots, y);
}

TEST(CubicSpline, ReproducesCubicsExactlyWithNotAKnotEnds) {
  const CubicSpline spline = cubic_spline();
  for (double s = -0.5; s < 5.5; s += 0.137) {
    EXPECT_NEAR(spline.value(s), 1.0 - 2.0 * s + 0.5 * s * s - 0.1 * s * s * s, 1e-12);
    EXPECT_NEAR(spline.derivative(s), -2.0 + s - 0.3 * s * s, 1e-11);
    EXPECT_NEAR(spline.second_derivative(s), 1.0 - 0.6 * s, 1e-10);
  }
}

TEST(CubicSpline, JetIsTheThreeEvaluationsBitForBit) {
  // A cubic is reproduced: the jet is its value, slope and curvature, and each of them the very
  // number of the one-at-a-time evaluation, inside, at the knots and beyond the ends.
  const CubicSpline spline = cubic_spline();
  std::vector<double> at = kCubicKnots;
  for (double s = -0.5; s < 5.5; s += 0.137) at.push_back(s);
  for (const double s : at) {
    const CubicSpline::Jet jet = spline.jet(s);
    EXPECT_EQ(jet.value, spline.value(s)) << s;
    EXPECT_EQ(jet.derivative, spline.derivative(s)) << s;
    EXPECT_EQ(jet.second_derivative, spline.second_derivative(s)) << s;
    EXPECT_NEAR(jet.second_derivative, 1.0 - 0.6 * s, 1e-10);
  }
  const CubicSpline line({0.0, 2.0}, {1.0, 5.0});
  EXPECT_EQ(line.jet(0.5).value, 2.0);
  EXPECT_EQ(line.jet(0.5).derivative, 2.0);
  EXPECT_EQ(line.jet(0.5).second_derivative, 0.0);
}

TEST(CubicSpline, ConvergesAtFourthOrderOnSmoothData) {
  auto error = [](int n) {
    std::vector<double> x, y;
    for (int i = 0; i <= n; ++i) { x.push_back(3.0 * i / n); y.push_back(std::sin(x.back())); }
    const CubicSpline s(x, y);
    double e = 0.0;
    for (double t = 0.0; t <= 3.0; t += 0.001) e = std::max(e, std::abs(s.value(t) - std::sin(t)));
    return e;
  };
  EXPECT_GT(error(10) / error(20), 12.0);  // ~16 for fourth order
}

TEST(CubicSpline, RejectsBadKnots) {
  EXPECT_THROW(CubicSpline({0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(CubicSpline({0.0, 1.0}, {1.0, NAN}), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::numerics
