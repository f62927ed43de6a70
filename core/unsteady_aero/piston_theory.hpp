#pragma once
// Piston theory (Lighthill 1953; Ashley & Zartarian 1956) for a thin airfoil in plunge and
// pitch. Each surface point acts as a piston in a 1-D column of gas:
//   p - p_inf = rho a w [1 + (gamma + 1)/4 (w/a) + ...],
// w the normal velocity of the surface into the fluid. With the upper and lower surfaces
// z = z_m(x, t) +- z_t(x) (z_t the half thickness), the part of the pressure jump linear in
// the motion is
//   first order:  Dp = 2 rho a W,
//   second order: Dp = 2 rho a W [1 + (gamma + 1)/2 M dz_t/dx],
// W = h' + (x - x_qc) alpha' + U alpha. So, with J_n = Int_0^2 (xi - 1/2)^n [1 + kappa s(xi)] dxi,
// kappa = (gamma + 1) M / 2 and s = dz_t/dx (zero for first order; J0 = 2, J1 = 1, J2 = 7/6):
//   L_h = -2 i J0 / (pi M k),   L_alpha = -2 (J0 + i k J1) / (pi M k^2),
//   M_h = -2 i J1 / (pi M k),   M_alpha = -2 (J1 + i k J2) / (pi M k^2).
// Valid for M^2 >> 1 or M k >> 1; it tends to the exact linear theory as M grows (the
// steady lift slope is 4/M against 4/beta).

#include <Eigen/Core>
#include <vector>

#include "core/flutter/chordwise_modes.hpp"
#include "core/unsteady_aero/oscillatory_coefficients.hpp"

namespace aeroresp::flutter {

// k > 0, mach > 1. `second_order` adds the thickness term of `section`.
OscillatoryCoefficients piston_theory_coefficients(double reduced_frequency_k, double mach, bool second_order,
                                                   const AirfoilSection& section = {});

// The generalized forces a_ij of chordwise_modes.hpp for any set of chordwise modes (a
// trailing-edge flap among them): the pressure is local, so
//   a_ij = -2 / (pi M k^2) Int (i k z_j + z_j') z_i [1 + kappa s(xi)] dxi.
Eigen::MatrixXcd piston_theory_generalized_forces(const std::vector<ChordwiseMode>& modes, double reduced_frequency_k,
                                                  double mach, bool second_order, const AirfoilSection& section = {});

}  // namespace aeroresp::flutter
