#pragma once
// Linearized supersonic flow about a thin airfoil oscillating in plunge and pitch (Garrick &
// Rubinow, NACA Rep. 846, 1946): the exact solution of the linearized problem, evaluated by
// quadrature of its Bessel-function kernel rather than by the low-frequency series.
//
// With chordwise coordinate xi = x/b from the leading edge (0..2), the upwash-induced upper
// surface potential is (derivation in docs/physics/flutter-aerodynamics.md)
//   phi(xi) = -(b/beta) Int_0^xi w(xi - r) e^{-i wbar r} J0(wbar r / M) dr,
//   beta = sqrt(M^2 - 1),  wbar = k M^2 / beta^2,
// the pressure jump is 2 rho (i omega + U d/dx) phi, and lift and moment follow by
// integrating by parts (phi(0) = 0), which leaves only integrals of the smooth kernel
// against polynomials; those are done by composite Gauss-Legendre quadrature with panels
// sized to the kernel's oscillation (error ~1e-13).

#include <Eigen/Core>
#include <vector>

#include "core/flutter/chordwise_modes.hpp"
#include "core/unsteady_aero/oscillatory_coefficients.hpp"

namespace aeroresp::flutter {

// k > 0, mach > 1 (throws std::invalid_argument otherwise).
OscillatoryCoefficients supersonic_coefficients(double reduced_frequency_k, double mach);

// The generalized forces a_ij of chordwise_modes.hpp for any set of chordwise modes (a
// trailing-edge flap among them). The same kernel, without the polynomial moments: with
// phi_j the potential of mode j and g a linear weight on [s_i, 2],
//   Int_{s_i}^2 g phi_j dxi = -(1/beta) Int K(r) G(r) dr,  G(r) = Int_{max(s_i, r + s_j)}^2 g(xi) w_j(xi - r) dxi,
// where G is a polynomial between the breakpoints r = s_i - s_j and 2 - s_j; the chord
// integral by parts keeps the boundary terms phi_j(2) z_i(2) - phi_j(s_i) z_i(s_i). Since the
// flow ahead of a hinge is undisturbed (no upstream influence), a flap's own loads are those
// of an airfoil of the flap's chord pitching about its leading edge (a test checks this).
Eigen::MatrixXcd supersonic_generalized_forces(const std::vector<ChordwiseMode>& modes, double reduced_frequency_k,
                                               double mach);

}  // namespace aeroresp::flutter
