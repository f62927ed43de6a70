#pragma once
// Quasi-steady aerodynamic stiffness of one bending mode: the coefficient of q in P/(q S)
// (the K_i of N-3C-70-2 eq. 4.31). The report drops it against the structural stiffness,
// |B sum K / omega^2| << 1 (eq. 4.33 -> 4.34); computing it lets a result show that it may.
//  - attached section (momentum theory, 4.22-4.25): -(2/S)(U_bar/U)^2 ([A phi phi'] - int A phi'^2 dx)
//    between its ends; over an attached body this is CR-326's slender-body A_mm term;
//  - separated region (4.20, q(t - dt) ~ q): phi(x_bar)[-dCN/dalpha_s phi'(x_bar)
//    - dCN/dalpha_N phi'(x_N) + dCN/dy (phi(x_N) - phi(x_bar))], and the same with the
//    axial-moment derivatives weighted by -c phi'(x_bar);
//  - fins: -C_N_alpha,fins phi(x_TE) phi'(x_TE).
// Signs: a section's angle of attack from the deflection is -phi' q (x aft).

#include "core/geometry/body_of_revolution.hpp"
#include "core/geometry/mode_shape.hpp"
#include "core/gust_aero/gust_aero_configuration.hpp"

namespace aeroresp::gust {

struct StiffnessCoefficients {
  double attached = 0.0, separated = 0.0, fins = 0.0;
  double total() const { return attached + separated + fins; }
};

StiffnessCoefficients stiffness_coefficients(const geometry::BodyOfRevolution& body, const geometry::ModeShape& shape,
                                             const GustAeroConfiguration& config);

}  // namespace aeroresp::gust
