#include "core/flutter/typical_section.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <numbers>

#include "core/unsteady_aero/flap_coefficients.hpp"
#include "core/parameter_error.hpp"

namespace aeroresp::flutter {
namespace {


// The bounds beyond sign and finiteness (docs/physics/flutter-typical-section.md, "Parameter
// ranges"): mu up to 1e6 (the air's inertia 1e-6 of the section's, far below any flutter effect
// yet far above rounding), frequency ratios up to 100 (a spring 100 times stiffer than the pitch
// spring is rigid for flutter), structural damping g up to 1 (the hysteretic model K (1 + i g) is
// a small-loss model; real structures have g of 0.005 to 0.05).
constexpr double kMaxMassRatio = 1e6;
constexpr double kMaxFrequencyRatio = 100.0;
constexpr double kMaxStructuralDamping = 1.0;

}  // namespace

void TypicalSection::validate() const {
  const double x = center_of_gravity_x_alpha, r2 = radius_of_gyration_squared;
  require_parameter(std::isfinite(elastic_axis_a) && elastic_axis_a >= -1.0 && elastic_axis_a <= 1.0, "/a",
                    "typical section: the elastic axis a must lie on the chord, -1 <= a <= 1");
  require_parameter(std::isfinite(x), "/x_alpha", "typical section: x_alpha must be finite");
  // The inertia about the centre of gravity, m b^2 (r^2 - x^2), must be positive.
  require_parameter(std::isfinite(r2) && r2 > x * x, "/r_alpha",
                    "typical section: r_alpha^2 must exceed x_alpha^2 (the inertia about the elastic axis includes "
                    "m (x_alpha b)^2)");
  require_parameter(mass_ratio_mu > 0.0 && mass_ratio_mu <= kMaxMassRatio, "/mu",
                    "typical section: the mass ratio mu = m/(pi rho b^2) must be > 0 and at most 1e6");
  // sigma = 0 is a free plunge (no plunge spring): a rigid-body mode, which the solvers track.
  require_parameter(frequency_ratio_sigma >= 0.0 && frequency_ratio_sigma <= kMaxFrequencyRatio, "/sigma",
                    "typical section: the frequency ratio sigma = omega_h/omega_alpha must lie in [0, 100]");
  require_parameter(structural_damping_g >= 0.0 && structural_damping_g <= kMaxStructuralDamping, "/g",
                    "typical section: structural damping g must lie in [0, 1]");
  require_parameter(semichord_m > 0.0 && std::isfinite(semichord_m), "/semichord_m",
                    "typical section: semichord must be > 0");
  require_parameter(pitch_frequency_rad_s > 0.0 && std::isfinite(pitch_frequency_rad_s), "/pitch_frequency_rad_s",
                    "typical section: pitch frequency must be > 0");
  require_parameter(density_kg_m3 > 0.0 && std::isfinite(density_kg_m3), "/density_kgpm3",
                    "typical section: density must be > 0");
  require_parameter(std::isfinite(mass_per_span_kg_m()) &&
                        std::isfinite(mass_per_span_kg_m() * r2 * semichord_m * semichord_m * pitch_frequency_rad_s *
                                      pitch_frequency_rad_s),
                    "/mu", "typical section: the mass and stiffness per span overflow a double");
  if (flap) {
    require_parameter(flap->hinge_c > -1.0 && flap->hinge_c < 1.0, "/flap/c",
                      "typical section: the flap hinge c must lie inside the chord, -1 < c < 1");
    require_parameter(std::isfinite(flap->static_moment_x_beta), "/flap/x_beta",
                      "typical section: x_beta must be finite");
    require_parameter(flap->radius_of_gyration_squared > 0.0 && std::isfinite(flap->radius_of_gyration_squared),
                      "/flap/r_beta", "typical section: r_beta^2 must be > 0");
    require_parameter(flap->frequency_ratio >= 0.0 && flap->frequency_ratio <= kMaxFrequencyRatio,
                      "/flap/frequency_ratio", "typical section: the flap frequency ratio must lie in [0, 100]");
    // The flap's inertia about its own c.g. and the coupling with pitch must leave the kinetic
    // energy positive for every motion.
    const Eigen::LLT<Eigen::MatrixXd> llt(typical_section_mass_matrix(*this));
    require_parameter(llt.info() == Eigen::Success, "/flap/r_beta",
                      "typical section: the mass matrix with the flap is not positive definite (r_beta^2 too small "
                      "for x_beta, or the flap's inertia inconsistent with x_alpha and r_alpha)");
  }
}

double TypicalSection::mass_per_span_kg_m() const {
  return mass_ratio_mu * std::numbers::pi * density_kg_m3 * semichord_m * semichord_m;  // seed eq. 24
}

Eigen::Matrix2cd plunge_pitch_aerodynamic_matrix(const OscillatoryCoefficients& c, double a, double b) {
  Eigen::Matrix2cd out;
  out << b * b * c.lift_due_to_plunge(), b * b * b * c.lift_due_to_pitch(a),  //
      b * b * b * c.moment_due_to_plunge(a), b * b * b * b * c.moment_due_to_pitch(a);
  return out;
}

Eigen::MatrixXd typical_section_mass_matrix(const TypicalSection& s) {
  const double m = s.mass_per_span_kg_m(), b = s.semichord_m;
  const double x = s.center_of_gravity_x_alpha, r2 = s.radius_of_gyration_squared;
  const int n = s.flap ? 3 : 2;
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n, n);
  mass(0, 0) = m;
  mass(0, 1) = mass(1, 0) = m * x * b;
  mass(1, 1) = m * r2 * b * b;
  if (s.flap) {
    const double static_moment = m * s.flap->static_moment_x_beta * b;
    const double inertia = m * s.flap->radius_of_gyration_squared * b * b;
    mass(0, 2) = mass(2, 0) = static_moment;
    mass(1, 2) = mass(2, 1) = inertia + (s.flap->hinge_c - s.elastic_axis_a) * b * static_moment;
    mass(2, 2) = inertia;
  }
  return mass;
}

FlutterModel typical_section_model(const TypicalSection& s) {
  s.validate();
  const double m = s.mass_per_span_kg_m(), b = s.semichord_m, wa = s.pitch_frequency_rad_s;
  const double r2 = s.radius_of_gyration_squared;
  const double wh = s.frequency_ratio_sigma * wa;
  FlutterModel model;
  model.mass = typical_section_mass_matrix(s);
  const int n = model.size();
  model.stiffness = Eigen::MatrixXd::Zero(n, n);
  model.stiffness(0, 0) = m * wh * wh;
  model.stiffness(1, 1) = m * r2 * b * b * wa * wa;
  model.structural_damping_g = Eigen::VectorXd::Constant(n, s.structural_damping_g);
  model.reference_semichord_m = b;
  model.reference_frequency_rad_s = wa;
  model.coordinate_names = {"h", "alpha"};
  const AerodynamicTheory theory = s.theory;
  const AirfoilSection section = s.section;
  const double a = s.elastic_axis_a;
  if (s.flap) {
    const double wb = s.flap->frequency_ratio * wa;
    model.stiffness(2, 2) = model.mass(2, 2) * wb * wb;
    model.coordinate_names.push_back("beta");
    const double c = s.flap->hinge_c;
    model.aerodynamic_matrix = [theory, section, a, b, c](double k, double mach) -> Eigen::MatrixXcd {
      return plunge_pitch_flap_aerodynamic_matrix(plunge_pitch_flap_coefficients(theory, k, mach, a, c, section), b);
    };
    return model;
  }
  model.aerodynamic_matrix = [theory, section, a, b](double k, double mach) -> Eigen::MatrixXcd {
    return plunge_pitch_aerodynamic_matrix(oscillatory_coefficients(theory, k, mach, section), a, b);
  };
  return model;
}

}  // namespace aeroresp::flutter
