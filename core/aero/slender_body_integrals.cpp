#include "core/aero/slender_body_integrals.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/numerics/gauss_legendre.hpp"

namespace aeroresp::aero {

SlenderBodyIntegrals slender_body_integrals(const geometry::BodyOfRevolution& body,
                                            const std::vector<geometry::ModeShape>& modes, double cg_station_m,
                                            double reference_diameter_m) {
  SlenderBodyIntegrals out;
  out.reference_diameter_m = reference_diameter_m > 0.0 ? reference_diameter_m : body.base_diameter_m();
  if (!(out.reference_diameter_m > 0.0)) throw std::invalid_argument("reference diameter must be > 0");
  const auto n = static_cast<Eigen::Index>(modes.size());
  out.A = Eigen::MatrixXd::Zero(n, n);
  out.B = Eigen::MatrixXd::Zero(n, n);
  out.C = Eigen::MatrixXd::Zero(n, n);
  out.D = out.D_bar = out.E = out.E_bar = out.G = out.G_bar = out.H = out.H_bar = Eigen::VectorXd::Zero(n);

  // Panels between every body station and spline knot: each integrand is then a polynomial of
  // degree <= 8 on a panel, which the 6-point Gauss rule integrates exactly.
  std::vector<double> breaks = body.stations_m();
  for (const auto& mode : modes) {
    for (double k : mode.stations_m()) {
      if (k > 0.0 && k < body.length_m()) breaks.push_back(k);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  const auto& rule = numerics::gauss_legendre(6);
  const double d0 = out.reference_diameter_m;
  Eigen::VectorXd y(n), dy(n), d2y(n);
  for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double a = breaks[p], b = breaks[p + 1];
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    // The radius slope is constant on a panel; take it from the panel middle.
    const double lambda_slope = 2.0 * body.radius_slope(mid) / d0;
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      const double x = mid + half * rule.nodes[k];
      const double w = rule.weights[k] * half;
      const double lambda = 2.0 * body.radius_m(x) / d0;
      const double ll = lambda * lambda_slope;  // lambda lambda'
      const double l2 = lambda * lambda;
      const double r = x - cg_station_m;
      for (Eigen::Index m = 0; m < n; ++m) {
        const auto shape = modes[static_cast<std::size_t>(m)].jet(x);
        y[m] = shape.value;
        dy[m] = shape.derivative;
        d2y[m] = shape.second_derivative;
      }
      for (int j = 0; j < 3; ++j) {
        const double rj = j == 0 ? 1.0 : (j == 1 ? r : r * r);
        out.F[j] += w * ll * rj;
        out.J[j] += w * l2 * rj;
      }
      for (Eigen::Index m = 0; m < n; ++m) {
        const double e = 2.0 * ll * dy[m] + l2 * d2y[m];
        out.D[m] += w * ll * y[m];
        out.D_bar[m] += w * ll * r * y[m];
        out.E[m] += w * e;
        out.E_bar[m] -= w * e * r;
        out.G[m] += w * l2 * y[m];
        out.G_bar[m] += w * l2 * r * y[m];
        out.H[m] += w * l2 * dy[m];
        out.H_bar[m] += w * l2 * r * dy[m];
        for (Eigen::Index i = 0; i < n; ++i) {
          out.A(m, i) -= w * y[m] * (2.0 * ll * dy[i] + l2 * d2y[i]);
          out.B(m, i) -= 2.0 * w * y[m] * (ll * y[i] + l2 * dy[i]);
          out.C(m, i) += w * l2 * y[m] * y[i];
        }
      }
    }
  }
  return out;
}

}  // namespace aeroresp::aero
