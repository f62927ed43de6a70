#include "core/unsteady_aero/tabulated_aerodynamics.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace aeroresp::flutter {

TabulatedAerodynamics::TabulatedAerodynamics(Function exact, const std::vector<double>& machs, double k_min, double k_max,
                                             int points_per_decade, double max_k_step)
    : exact_(std::move(exact)) {
  if (!exact_) throw std::invalid_argument("tabulated aerodynamics: no function to tabulate");
  if (!(k_min > 0.0) || !(k_max > k_min) || !std::isfinite(k_max) || points_per_decade < 4 || !(max_k_step > 0.0))
    throw std::invalid_argument("tabulated aerodynamics: need 0 < k_min < k_max, >= 4 points per decade, max_k_step > 0");
  step_ = std::log(10.0) / points_per_decade;
  kappa_ = max_k_step / step_;  // du/dk -> 1/kappa at large k, so dk -> max_k_step
  u_min_ = grid_coordinate(k_min);
  points_ = std::max(4, static_cast<int>(std::ceil((grid_coordinate(k_max) - u_min_) / step_)) + 1);
  // Node k_i from u_i: Newton on g(s) = s + e^s/kappa - u in s = ln k (convex and increasing,
  // so Newton from a point with g >= 0 descends monotonically onto the root).
  std::vector<double> nodes(points_);
  for (int i = 0; i < points_; ++i) {
    const double u = u_min_ + i * step_;
    double s = u;
    for (int it = 0; it < 100; ++it) {
      const double e = std::exp(s) / kappa_, g = s + e - u;
      const double ds = g / (1.0 + e);
      s -= ds;
      if (std::abs(ds) < 1e-15 * std::max(1.0, std::abs(s))) break;
    }
    nodes[i] = std::exp(s);
  }
  for (double mach : machs) {
    Table t{mach, {}};
    t.k2a.reserve(points_);
    for (double k : nodes) t.k2a.push_back(k * k * exact_(k, mach));
    tables_.push_back(std::move(t));
  }
}

double TabulatedAerodynamics::grid_coordinate(double k) const { return std::log(k) + k / kappa_; }

Eigen::MatrixXcd TabulatedAerodynamics::operator()(double k, double mach) const {
  const Table* table = nullptr;
  for (const Table& t : tables_)
    if (t.mach == mach) table = &t;
  const double u = (grid_coordinate(k) - u_min_) / step_;
  if (!table || !(u >= 0.0) || u > points_ - 1) return exact_(k, mach);
  // The 4-point stencil i-1..i+2 around u, clamped to the grid.
  const int i = std::clamp(static_cast<int>(std::floor(u)), 1, points_ - 3);
  const double t = u - i;  // in [-1, 2]
  // Lagrange weights for nodes -1, 0, 1, 2.
  const double w0 = -t * (t - 1.0) * (t - 2.0) / 6.0;
  const double w1 = (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0;
  const double w2 = -(t + 1.0) * t * (t - 2.0) / 2.0;
  const double w3 = (t + 1.0) * t * (t - 1.0) / 6.0;
  const auto& a = table->k2a;
  return (w0 * a[i - 1] + w1 * a[i] + w2 * a[i + 1] + w3 * a[i + 2]) / (k * k);
}

TabulatedAerodynamics::Function TabulatedAerodynamics::as_function() const {
  auto shared = std::make_shared<TabulatedAerodynamics>(*this);
  return [shared](double k, double mach) { return (*shared)(k, mach); };
}

}  // namespace aeroresp::flutter
