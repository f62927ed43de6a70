#pragma once
// Incompressible oscillatory coefficients of a flat plate in plunge and pitch (Theodorsen,
// NACA Rep. 496), in the notation of oscillatory_coefficients.hpp:
//   L_h = 1 - 2 i C/k,  L_alpha = 1/2 - i (1 + 2 C)/k - 2 C/k^2,  M_h = 1/2,  M_alpha = 3/8 - i/k.

#include "core/unsteady_aero/oscillatory_coefficients.hpp"

namespace aeroresp::flutter {

OscillatoryCoefficients incompressible_coefficients(double reduced_frequency_k);

}  // namespace aeroresp::flutter
