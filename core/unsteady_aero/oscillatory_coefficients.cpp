#include "core/unsteady_aero/oscillatory_coefficients.hpp"

#include <stdexcept>

#include "core/unsteady_aero/incompressible_aerodynamics.hpp"
#include "core/unsteady_aero/piston_theory.hpp"
#include "core/unsteady_aero/supersonic_oscillating_airfoil.hpp"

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
