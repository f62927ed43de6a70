#include "core/flutter/oscillatory_coefficients.hpp"

#include <stdexcept>

#include "core/flutter/incompressible_aerodynamics.hpp"
#include "core/flutter/piston_theory.hpp"
#include "core/flutter/supersonic_oscillating_airfoil.hpp"

namespace aeroresp::flutter {

OscillatoryCoefficients oscillatory_coefficients(AerodynamicTheory theory, double k, double mach,
                                                 const AirfoilSection& section) {
  switch (theory) {
    case AerodynamicTheory::Theodorsen:
      return incompressible_coefficients(k);
    case AerodynamicTheory::Supersonic:
      return supersonic_coefficients(k, mach);
    case AerodynamicTheory::PistonFirstOrder:
      return piston_theory_coefficients(k, mach, false, section);
    case AerodynamicTheory::PistonSecondOrder:
      return piston_theory_coefficients(k, mach, true, section);
  }
  throw std::invalid_argument("oscillatory_coefficients: unknown theory");
}

}  // namespace aeroresp::flutter
