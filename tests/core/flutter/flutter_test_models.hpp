#pragma once
// Flutter models shared by the flutter tests and benchmarks, so each literature case is
// written once.

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "core/flutter/assumed_modes.hpp"
#include "core/flutter/swept_surface.hpp"
#include "core/flutter/typical_section.hpp"

namespace aeroresp::flutter::test_models {

// Hodges & Pierce, "Introduction to Structural Dynamics and Aeroelasticity" (2nd ed., 2011),
// sec. 5.5-5.6: a = -1/5, e = -1/10 (so x_theta = e - a = 1/10), mu = 20, r^2 = 6/25,
// sigma = 2/5.
inline TypicalSection hodges_pierce_section() {
  TypicalSection s;
  s.elastic_axis_a = -0.2;
  s.center_of_gravity_x_alpha = 0.1;
  s.radius_of_gyration_squared = 0.24;
  s.mass_ratio_mu = 20.0;
  s.frequency_ratio_sigma = 0.4;
  return s;
}

// The SWS-1 stabilizer (docs/catalog/sws-stabilizers.md): planform of the seed's Table 1
// (sweep 43 deg 14 min), m and I per metre of elastic axis with the seed's taper laws.
inline SweptSurface sws1_planform() {
  SweptSurface s;
  s.semispan_m = 0.3175;
  s.root_chord_m = 0.254;
  s.tip_chord_m = 0.127;
  s.sweep_rad = (43.0 + 14.0 / 60.0) * std::numbers::pi / 180.0;
  s.elastic_axis_chord_fraction = 0.40;
  s.cg_chord_fraction = 0.50;
  s.mass_kg_per_m = {0.74652, 2.0};
  s.inertia_kgm2_per_m = {0.00159784, 4.0};
  return s;
}

// SWS-1 with four modes (two bending, torsion, rigid pitch; seed App. I) on the measured
// uncoupled frequencies: the p-k benchmark's surface.
inline FlutterModel sws1_four_mode_model(AerodynamicTheory theory) {
  const SweptSurface s = sws1_planform();
  const AssumedModes modes(s.elastic_axis_length_m(), {2, 1, true, ShapeFamily::SeedPolynomials},
                           RigidPitch{s.sweep_rad, 0.061722, 0.00115, 0.0});
  const Eigen::MatrixXd mass = generalized_mass(s.beam(), modes);
  const Eigen::Vector4d omega = 2.0 * std::numbers::pi * Eigen::Vector4d(64.5, 239.0, 214.0, 98.3);
  SurfaceAerodynamicsOptions options;
  options.theory = theory;
  return swept_surface_model(s, modes, stiffness_from_uncoupled_frequencies(mass, omega), Eigen::VectorXd::Zero(4),
                             omega(2), options);
}

// SWS-1 with one bending and one torsion mode on 53.5 and 214 Hz, exact supersonic strips of the
// 6 % section: the case whose torsion p-k branch was once drawn onto the bending root at
// cross-flow Mach 1.17 (rho = 0.925, M = 1.6).
inline FlutterModel sws1_two_mode_supersonic_model() {
  const SweptSurface s = sws1_planform();
  const AssumedModes modes(s.elastic_axis_length_m(), {1, 1, false, ShapeFamily::SeedPolynomials});
  const Eigen::MatrixXd mass = generalized_mass(s.beam(), modes);
  const Eigen::MatrixXd k = stiffness_from_uncoupled_frequencies(mass, 2.0 * std::numbers::pi * Eigen::Vector2d(53.5, 214.0));
  SurfaceAerodynamicsOptions options;
  options.theory = AerodynamicTheory::Supersonic;
  options.section.thickness_ratio = 0.06;
  return swept_surface_model(s, modes, k, Eigen::VectorXd::Zero(2), std::sqrt(k(1, 1) / mass(1, 1)), options);
}

// The Goland wing (Goland, J. Appl. Mech. 12, 1945; properties as tabulated by Patil, Hodges &
// Cesnik, J. Aircraft 38(1), 2001): uniform, unswept, semispan 6.096 m, chord 1.8288 m, elastic
// axis 33 % and c.g. 43 % chord, m = 35.71 kg/m, I_alpha = 8.64 kg m, EI = 9.77e6 N m^2,
// GJ = 0.987e6 N m^2; published flutter 137 m/s and 70.7 rad/s at sea level.
inline SweptSurface goland_wing() {
  SweptSurface s;
  s.semispan_m = 6.096;
  s.root_chord_m = s.tip_chord_m = 1.8288;
  s.elastic_axis_chord_fraction = 0.33;
  s.cg_chord_fraction = 0.43;
  s.mass_kg_per_m = {35.71, 0.0};
  s.inertia_kgm2_per_m = {8.64, 0.0};
  s.bending_stiffness_nm2 = {9.77e6, 0.0};
  s.torsion_stiffness_nm2 = {0.987e6, 0.0};
  return s;
}

}  // namespace aeroresp::flutter::test_models
