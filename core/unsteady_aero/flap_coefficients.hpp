#pragma once
// A thin airfoil in plunge, pitch and a trailing-edge flap: Theodorsen's three degrees of
// freedom (NACA Rep. 496, 1935), in the sign conventions of oscillatory_coefficients.hpp
// extended by the flap rotation beta about a hinge c semichords aft of midchord, positive
// trailing edge DOWN (the same rotational sense as a nose-up alpha):
//   z(x) = h + alpha (x - a b) + beta (x - c b) [x > c b],  z positive down.
// The 3 x 3 dimensionless matrix `a` gives, with time factor e^{i omega t},
//   P       / (pi rho b^3 omega^2) = a(0,0) h/b + a(0,1) alpha + a(0,2) beta   (force, down)
//   M_alpha / (pi rho b^4 omega^2) = a(1,0) h/b + a(1,1) alpha + a(1,2) beta   (about a, nose up)
//   M_beta  / (pi rho b^4 omega^2) = a(2,0) h/b + a(2,1) alpha + a(2,2) beta   (hinge moment,
//                                                                             in the beta sense)
// The upper-left 2 x 2 block is [L_hh, L_halpha; M_alphah, M_alphaalpha] of the seed's eqs.
// 26-32 for the same theory. Derivations and checks: docs/physics/flutter-aerodynamics.md.

#include <Eigen/Core>

#include "core/unsteady_aero/oscillatory_coefficients.hpp"

namespace aeroresp::flutter {

// k > 0; -1 <= a <= 1; -1 < c < 1; mach > 1 for the supersonic and piston theories. Throws
// std::invalid_argument otherwise.
Eigen::Matrix3cd plunge_pitch_flap_coefficients(AerodynamicTheory theory, double reduced_frequency_k, double mach,
                                                double elastic_axis_a, double hinge_c,
                                                const AirfoilSection& section = {});

// The aerodynamic matrix A of flutter_solution.hpp (F = pi rho omega^2 A q) for
// q = (h [m], alpha [rad], beta [rad]) per unit span: A = S a S with S = diag(1, b, b) b, i.e.
// A(0,0) = b^2 a(0,0), A(0,1) = b^3 a(0,1), A(1,2) = b^4 a(1,2), ...
Eigen::Matrix3cd plunge_pitch_flap_aerodynamic_matrix(const Eigen::Matrix3cd& coefficients, double semichord_m);

}  // namespace aeroresp::flutter
