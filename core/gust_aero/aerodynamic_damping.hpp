#pragma once
// Quasi-steady aerodynamic damping of one bending mode (N-3C-70-2 eqs. 4.31-4.34):
//   zeta_T = zeta - B/(2 omega U) (sum D_i + D_fins),   B = q S / m~.
// The D's are the coefficients of qdot/U in P/(q S) once q(t - dt) ~ q(t) - dt qdot(t)
// (eq. 4.21 with cos(omega dt) = 1, sin(omega dt) = omega dt):
//  - attached flow (momentum theory): the section [x_i, x_i+1] gives -(2/S) [A phi^2] between
//    its ends, scaled by (U_bar/U)^2 in an effective-area region; over a body in attached flow
//    the sum telescopes to -(2/S) A_base phi(L)^2, the slender-body damping of CR-326's
//    equations of motion (its B_mm term);
//  - separated region (eq. 4.20): phi(x_bar) [-dCN/dalpha_s phi(x_bar)
//    + dCN/dalpha_N (phi'(x_N) U dt - phi(x_N)) - dCN/dy phi(x_N) U dt] and the same with the
//    axial-moment derivatives weighted by -c phi'(x_bar), U dt = (x_bar - x_N)/(U_bar/U) (4.32);
//  - fins: -C_N_alpha,fins phi(x_TE)^2.

#include "core/geometry/body_of_revolution.hpp"
#include "core/geometry/mode_shape.hpp"
#include "core/gust_aero/gust_aero_configuration.hpp"
#include "core/gust_aero/lumped_gust_forces.hpp"

namespace aeroresp::gust {

struct DampingCoefficients {
  double attached = 0.0;   // sum of the attached-flow D_i
  double separated = 0.0;  // sum of the separated-region D_i
  double fins = 0.0;       // D_fins
  double total() const { return attached + separated + fins; }
};

DampingCoefficients damping_coefficients(const geometry::BodyOfRevolution& body, const geometry::ModeShape& shape,
                                         const GustAeroConfiguration& config);

struct ModalDamping {
  double structural = 0.0;   // zeta
  double aerodynamic = 0.0;  // -B sum D / (2 omega U)
  double total() const { return structural + aerodynamic; }
};

// omega in rad/s; the generalized mass belongs to the shape's normalization.
ModalDamping modal_damping(const DampingCoefficients& d, const FlowState& flow, double reference_area_m2,
                           double omega_rad_s, double generalized_mass_kg, double structural_damping_ratio);

}  // namespace aeroresp::gust
