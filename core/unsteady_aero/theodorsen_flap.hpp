#pragma once
// Incompressible loads on a flat plate with a trailing-edge flap: Theodorsen's T-functions
// (NACA Rep. 496, 1935, eqs. for P, M_alpha and T_beta), written in the 3 x 3 form of
// flap_coefficients.hpp. With F = sqrt(1 - c^2) and A = arccos c,
//   T1  = -F (2 + c^2)/3 + c A            T4  = -A + c F
//   T3  = -(1/8 + c^2) A^2 + c F A (7 + 2c^2)/4 - (1 - c^2)(5c^2 + 4)/8
//   T5  = -(1 - c^2) - A^2 + 2 c F A      T7  = -(1/8 + c^2) A + c F (7 + 2c^2)/8
//   T8  = -F (2c^2 + 1)/3 + c A           T9  = (F^3/3 + a T4)/2
//   T10 = F + A                           T11 = A (1 - 2c) + F (2 - c)
//   T12 = F (2 + c) - A (2c + 1)          T13 = (-T7 - (c - a) T1)/2
// and the 3/4-chord downwash Q = U alpha + h' + b(1/2 - a) alpha' + (U/pi) T10 beta
// + (b/2pi) T11 beta', the loads are (lift L up, P = -L):
//   L       = pi rho b^2 [h'' + U alpha' - b a alpha'' - (U/pi) T4 beta' - (b/pi) T1 beta'']
//             + 2 pi rho U b C(k) Q
//   M_alpha = pi rho b^2 [b a h'' - U b (1/2 - a) alpha' - b^2 (1/8 + a^2) alpha''
//             - (U^2/pi)(T4 + T10) beta + (U b/pi)(-T1 + T8 + (c - a) T4 - T11/2) beta'
//             + (b^2/pi)(T7 + (c - a) T1) beta''] + 2 pi rho U b^2 (a + 1/2) C(k) Q
//   M_beta  = pi rho b^2 [(b/pi) T1 h'' + (U b/pi)(2 T9 + T1 - (a - 1/2) T4) alpha'
//             - (2 b^2/pi) T13 alpha'' - (U/pi)^2 (T5 - T4 T10) beta + (U b/2pi^2) T4 T11 beta'
//             + (b/pi)^2 T3 beta''] - rho U b^2 T12 C(k) Q
// The OCR-free check of every term is in tests/core/unsteady_aero/flap_coefficients_test.cpp: a flap
// hinged at the leading edge is a pitch about it; the apparent mass is symmetric positive
// definite; the steady lift and hinge moment are Glauert's thin-airfoil values.

#include <Eigen/Core>

namespace aeroresp::flutter {

// Theodorsen's T1..T13 at hinge c (T2 and T6 do not enter the loads).
struct TheodorsenFlapFunctions {
  double T1, T3, T4, T5, T7, T8, T9, T10, T11, T12, T13;
};
TheodorsenFlapFunctions theodorsen_flap_functions(double hinge_c, double elastic_axis_a);

// The 3 x 3 coefficients of flap_coefficients.hpp for incompressible flow. k > 0.
Eigen::Matrix3cd theodorsen_flap_coefficients(double reduced_frequency_k, double elastic_axis_a, double hinge_c);

}  // namespace aeroresp::flutter
