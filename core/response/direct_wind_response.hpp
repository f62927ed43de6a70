#pragma once
// The second, independent route to wind responses (no response kernel, no truncation): the
// generalized wind forces are the convolution of the wind with the impulsive growth functions,
//   N(t) = int_0^t N_i(s) v(t - s) ds   (II's impulse is a delta: N = N_inf v(t)),
// and the state-space model is integrated directly with them (exact discretization, quadratic
// hold). The impulsive growth functions are smooth between penetration events and die out
// with f0's tail, so the s-integral runs over [0, settle] in Gauss-Legendre panels split at
// the events.

#include <map>
#include <string>
#include <vector>

#include "core/response/band_wind_response.hpp"

namespace aeroresp::response {

// Responses at the same window altitudes and step as band_wind_response(...) would report.
std::map<std::string, std::vector<double>> direct_wind_response(const vehicle::Vehicle& vehicle,
                                                                 const vehicle::VehicleBand& band,
                                                                 const wind::WindProfile& wind,
                                                                 aero::Representation representation,
                                                                 const std::vector<std::string>& coordinates,
                                                                 const WindResponseOptions& settings);

}  // namespace aeroresp::response
