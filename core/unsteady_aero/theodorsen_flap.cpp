#include "core/unsteady_aero/theodorsen_flap.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>
#include <numbers>

#include "core/unsteady_aero/theodorsen_function.hpp"

namespace aeroresp::flutter {
namespace {
}  // namespace

TheodorsenFlapFunctions theodorsen_flap_functions(double c, double a) {
  if (!(c > -1.0 && c < 1.0)) throw std::invalid_argument("theodorsen_flap_functions: hinge c must be in (-1, 1)");
  const double f = std::sqrt(1.0 - c * c), ac = std::acos(c), c2 = c * c;
  TheodorsenFlapFunctions t{};
  t.T1 = -f * (2.0 + c2) / 3.0 + c * ac;
  t.T3 = -(0.125 + c2) * ac * ac + 0.25 * c * f * ac * (7.0 + 2.0 * c2) - 0.125 * (1.0 - c2) * (5.0 * c2 + 4.0);
  t.T4 = -ac + c * f;
  t.T5 = -(1.0 - c2) - ac * ac + 2.0 * c * f * ac;
  t.T7 = -(0.125 + c2) * ac + 0.125 * c * f * (7.0 + 2.0 * c2);
  t.T8 = -f * (2.0 * c2 + 1.0) / 3.0 + c * ac;
  t.T9 = 0.5 * (f * f * f / 3.0 + a * t.T4);
  t.T10 = f + ac;
  t.T11 = ac * (1.0 - 2.0 * c) + f * (2.0 - c);
  t.T12 = f * (2.0 + c) - ac * (2.0 * c + 1.0);
  t.T13 = 0.5 * (-t.T7 - (c - a) * t.T1);
  return t;
}

Eigen::Matrix3cd theodorsen_flap_coefficients(double k, double a, double c) {
  if (!(k > 0.0) || !std::isfinite(k)) throw std::invalid_argument("theodorsen_flap_coefficients: k must be finite and > 0");
  const TheodorsenFlapFunctions t = theodorsen_flap_functions(c, a);
  const std::complex<double> ck = theodorsen_function(k), i(0.0, 1.0);
  const double pi = std::numbers::pi, k2 = k * k;
  // Q / (b omega) per unit h/b, alpha and beta (h' = i omega h, U = b omega / k).
  const std::complex<double> q_h = i, q_alpha = 1.0 / k + (0.5 - a) * i,
                             q_beta = t.T10 / (pi * k) + i * t.T11 / (2.0 * pi);
  Eigen::Matrix3cd m;
  // P = -L: the circulatory part is -2 C/k times Q/(b omega).
  const std::complex<double> lift_circ = -2.0 * ck / k;
  m(0, 0) = 1.0 + lift_circ * q_h;
  m(0, 1) = -a - i / k + lift_circ * q_alpha;
  m(0, 2) = (-t.T1 + i * t.T4 / k) / pi + lift_circ * q_beta;
  // M_alpha: the circulatory lift acts at the quarter chord, (1/2 + a) b ahead of the axis.
  const std::complex<double> moment_circ = (1.0 + 2.0 * a) * ck / k;
  m(1, 0) = -a + moment_circ * q_h;
  m(1, 1) = (0.125 + a * a) - (0.5 - a) * i / k + moment_circ * q_alpha;
  m(1, 2) = -(t.T4 + t.T10) / (pi * k2) + i * (-t.T1 + t.T8 + (c - a) * t.T4 - 0.5 * t.T11) / (pi * k) -
            (t.T7 + (c - a) * t.T1) / pi + moment_circ * q_beta;
  // M_beta: the circulatory part -rho U b^2 T12 C Q.
  const std::complex<double> hinge_circ = -t.T12 * ck / (pi * k);
  m(2, 0) = -t.T1 / pi + hinge_circ * q_h;
  m(2, 1) = i * (2.0 * t.T9 + t.T1 - (a - 0.5) * t.T4) / (pi * k) + 2.0 * t.T13 / pi + hinge_circ * q_alpha;
  m(2, 2) = -(t.T5 - t.T4 * t.T10) / (pi * pi * k2) + i * t.T4 * t.T11 / (2.0 * pi * pi * k) - t.T3 / (pi * pi) +
            hinge_circ * q_beta;
  return m;
}

}  // namespace aeroresp::flutter
