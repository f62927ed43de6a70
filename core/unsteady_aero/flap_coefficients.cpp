#include "core/unsteady_aero/flap_coefficients.hpp"

#include <cmath>
#include <stdexcept>

#include "core/flutter/chordwise_modes.hpp"
#include "core/unsteady_aero/piston_theory.hpp"
#include "core/unsteady_aero/supersonic_oscillating_airfoil.hpp"
#include "core/unsteady_aero/theodorsen_flap.hpp"

namespace aeroresp::flutter {

Eigen::Matrix3cd plunge_pitch_flap_coefficients(AerodynamicTheory theory, double k, double mach, double a, double c,
                                                const AirfoilSection& section) {
  if (!(a >= -1.0 && a <= 1.0)) throw std::invalid_argument("flap coefficients: the axis a must lie on the chord");
  if (!(c > -1.0 && c < 1.0)) throw std::invalid_argument("flap coefficients: the hinge c must lie inside the chord");
  switch (theory) {
    case AerodynamicTheory::Theodorsen:
      return theodorsen_flap_coefficients(k, a, c);
    case AerodynamicTheory::Supersonic:
      return supersonic_generalized_forces(plunge_pitch_flap_modes(a, c), k, mach);
    case AerodynamicTheory::PistonFirstOrder:
      return piston_theory_generalized_forces(plunge_pitch_flap_modes(a, c), k, mach, false, section);
    case AerodynamicTheory::PistonSecondOrder:
      return piston_theory_generalized_forces(plunge_pitch_flap_modes(a, c), k, mach, true, section);
  }
  throw std::invalid_argument("flap coefficients: unknown theory");
}

Eigen::Matrix3cd plunge_pitch_flap_aerodynamic_matrix(const Eigen::Matrix3cd& coefficients, double b) {
  const Eigen::Vector3cd s(b, b * b, b * b);
  return s.asDiagonal() * coefficients * s.asDiagonal();
}

}  // namespace aeroresp::flutter
