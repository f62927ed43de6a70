#include "core/unsteady_aero/incompressible_aerodynamics.hpp"

#include <cmath>
#include <stdexcept>

#include "core/unsteady_aero/theodorsen_function.hpp"

namespace aeroresp::flutter {

OscillatoryCoefficients incompressible_coefficients(double k) {
  if (!(k > 0.0) || !std::isfinite(k)) throw std::invalid_argument("incompressible_coefficients: k must be finite and > 0");
  const std::complex<double> c = theodorsen_function(k);
  const std::complex<double> i(0.0, 1.0);
  OscillatoryCoefficients out;
  // Circulatory lift acts at the quarter chord, so it enters M_h and M_alpha not at all; the
  // remaining terms are the apparent mass and the pitch-rate (1/k) moment.
  out.L_h = 1.0 - 2.0 * i * c / k;
  out.L_alpha = 0.5 - i * (1.0 + 2.0 * c) / k - 2.0 * c / (k * k);
  out.M_h = 0.5;
  out.M_alpha = 3.0 / 8.0 - i / k;
  return out;
}

}  // namespace aeroresp::flutter
