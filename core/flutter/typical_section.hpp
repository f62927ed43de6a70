#pragma once
// The typical section: a rigid 2-D airfoil on a plunge spring and a pitch spring about its
// elastic axis (BAH "Aeroelasticity" sec. 9-2; Hodges & Pierce ch. 5), as an n = 2
// FlutterModel with coordinates q = (h [m], alpha [rad]), h positive down, alpha nose up.
//
// Per unit span (m = mass per span, b = semichord):
//   M = [ m          m x_a b     ]     K = [ m omega_h^2   0                   ]
//       [ m x_a b    m r_a^2 b^2 ]         [ 0             m r_a^2 b^2 omega_a^2 ]
//   A(k, Mach) = [ b^2 L_hh      b^3 L_halpha     ]   (flutter_solution.hpp, F = pi rho omega^2 A q)
//                [ b^3 M_alphah  b^4 M_alphaalpha ]
// with the dimensionless parameters
//   a    elastic axis, semichords aft of midchord;
//   x_a  centre of gravity aft of the elastic axis, semichords;
//   r_a^2 = I_alpha / (m b^2), radius of gyration about the elastic axis squared;
//   mu   = m / (pi rho b^2), mass ratio (seed eq. 24);
//   sigma = omega_h / omega_alpha (uncoupled frequencies);
//   g    structural damping of both springs.
// Reference frequency omega_ref = omega_alpha, reference semichord b, so a solution's
// speed_ratio is U/(b omega_alpha) and frequency_ratio is omega/omega_alpha.
//
// With a trailing-edge flap (Theodorsen's third degree of freedom, NACA Rep. 496), q gains
// the flap rotation beta about the hinge c (semichords aft of midchord), trailing edge down,
// and (Theodorsen & Garrick, NACA Rep. 685, notation)
//   M = [ m     S_a                      S_b                  ]   S_a = m x_a b, S_b = m x_b b,
//       [ S_a   I_a                      I_b + (c - a) b S_b  ]   I_a = m r_a^2 b^2 (whole
//       [ S_b   I_b + (c - a) b S_b      I_b                  ]   section, flap included),
//   K = diag(m omega_h^2, I_a omega_a^2, I_b omega_b^2),          I_b = m r_b^2 b^2,
// x_b the flap's static moment about the hinge and r_b^2 its inertia about the hinge, both per
// m b (resp. m b^2); the cross term I_b + (c - a) b S_b is the flap's product of inertia about
// the elastic axis and the hinge. Aerodynamics: flap_coefficients.hpp.

#include <Eigen/Core>
#include <optional>

#include "core/flutter/flutter_solution.hpp"
#include "core/unsteady_aero/oscillatory_coefficients.hpp"

namespace aeroresp::flutter {

struct TrailingEdgeFlap {
  double hinge_c = 0.6;                   // hinge, semichords aft of midchord, -1 < c < 1
  double static_moment_x_beta = 0.0;      // x_beta = S_beta/(m b): flap c.g. aft of the hinge
  double radius_of_gyration_squared = 0.01;  // r_beta^2 = I_beta/(m b^2), about the hinge
  double frequency_ratio = 0.5;           // omega_beta / omega_alpha (uncoupled), >= 0
};

struct TypicalSection {
  double elastic_axis_a = 0.0;
  double center_of_gravity_x_alpha = 0.0;
  double radius_of_gyration_squared = 0.25;  // r_alpha^2
  double mass_ratio_mu = 10.0;
  double frequency_ratio_sigma = 0.5;        // omega_h / omega_alpha
  double structural_damping_g = 0.0;
  // Dimensional scale; the dimensionless flutter speed and frequency do not depend on them.
  double semichord_m = 1.0;
  double pitch_frequency_rad_s = 1.0;        // omega_alpha
  double density_kg_m3 = 1.225;              // m = mu pi rho b^2 follows from it
  AerodynamicTheory theory = AerodynamicTheory::Theodorsen;
  AirfoilSection section;
  std::optional<TrailingEdgeFlap> flap;      // absent: plunge and pitch only

  // Throws std::invalid_argument for a non-physical set (r_a^2 <= x_a^2, mu <= 0, a mass
  // matrix that is not positive definite with the flap, ...).
  void validate() const;
  double mass_per_span_kg_m() const;
  FlightCondition condition(double mach = 0.0) const { return {density_kg_m3, mach}; }
};

// The 2 x 2 aerodynamic matrix A of one plunge-pitch strip of unit span about axis a.
Eigen::Matrix2cd plunge_pitch_aerodynamic_matrix(const OscillatoryCoefficients& coefficients,
                                                 double elastic_axis_a, double semichord_m);

// The structural mass matrix M (2 x 2, or 3 x 3 with the flap).
Eigen::MatrixXd typical_section_mass_matrix(const TypicalSection& section);

// The typical section as a FlutterModel (coordinate names "h", "alpha" and, with the flap,
// "beta").
FlutterModel typical_section_model(const TypicalSection& section);

}  // namespace aeroresp::flutter
