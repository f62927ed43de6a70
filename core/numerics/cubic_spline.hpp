#pragma once
// Interpolating cubic spline with not-a-knot end conditions (natural when only three knots
// are given; linear with two). Continuous value, slope and curvature.

#include <vector>

namespace aeroresp::numerics {

class CubicSpline {
 public:
  CubicSpline() = default;
  // Knots strictly increasing, at least two. Throws std::invalid_argument otherwise.
  CubicSpline(std::vector<double> knots, std::vector<double> values);

  // Outside the knots the end cubic is extended.
  double value(double x) const;
  double derivative(double x) const;
  double second_derivative(double x) const;
  // The three at once, the interval found once: each the very expression of its own function.
  struct Jet {
    double value, derivative, second_derivative;
  };
  Jet jet(double x) const;
  const std::vector<double>& knots() const { return x_; }
  const std::vector<double>& values() const { return y_; }

 private:
  std::size_t interval(double x) const;
  std::vector<double> x_, y_, m_;  // m_ = second derivatives at the knots
};

}  // namespace aeroresp::numerics
