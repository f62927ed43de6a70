#include "core/unsteady_aero/theodorsen_function.hpp"

#include <cmath>
#include <stdexcept>

namespace aeroresp::flutter {

std::complex<double> theodorsen_function(double k) {
  if (!(k >= 0.0) || !std::isfinite(k)) throw std::invalid_argument("theodorsen_function: k must be finite and >= 0");
  if (k == 0.0) return {1.0, 0.0};
  // The ratio is well conditioned at both ends: Y_1(k) ~ -2/(pi k) dominates as k -> 0 and
  // drives C to 1; H1 ~ i H0 as k -> inf drives it to 1/2.
  const double j0 = std::cyl_bessel_j(0.0, k), j1 = std::cyl_bessel_j(1.0, k);
  const double y0 = std::cyl_neumann(0.0, k), y1 = std::cyl_neumann(1.0, k);
  const std::complex<double> h0(j0, -y0), h1(j1, -y1);
  const std::complex<double> i(0.0, 1.0);
  return h1 / (h1 + i * h0);
}

}  // namespace aeroresp::flutter
