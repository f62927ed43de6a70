#pragma once
// Theodorsen's circulation function C(k) = F(k) + i G(k) = H1(k) / (H1(k) + i H0(k)), with
// H_n = H_n^(2) = J_n - i Y_n the Hankel functions of the second kind (time factor
// e^{i omega t}; Theodorsen, NACA Rep. 496, 1935). C(0) = 1, C(inf) = 1/2, G <= 0.

#include <complex>

namespace aeroresp::flutter {

// k >= 0 (k = 0 returns the quasi-steady limit 1); throws std::invalid_argument otherwise.
std::complex<double> theodorsen_function(double reduced_frequency_k);

}  // namespace aeroresp::flutter
