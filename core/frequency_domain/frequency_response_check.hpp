#pragma once
// The check of a band's frequency responses H(f) three ways: the modal route of
// frequency_response (the one the turbulence responses use) against the LU resolvent
// (resolvent_frequency_response) and against the Fourier transform of the time-domain impulsive
// response (impulsive_response_transform), at a few frequencies of the job's grid. Each
// difference is the largest over the check frequencies, relative to the largest |H| of the
// output there; the two routes agree with the modal one when both are within kTolerance.

#include <map>
#include <string>
#include <vector>

#include "core/aero/growth_functions.hpp"
#include "core/response/band_wind_response.hpp"
#include "core/vehicle/vehicle.hpp"

namespace aeroresp::response {

struct FrequencyResponseCheck {
  // The relative difference up to which two routes agree.
  static constexpr double kTolerance = 1e-4;
  // The impulsive responses transformed are this long (the free response after them is added in
  // closed form and is small by then).
  static constexpr double kRecordS = 60.0;

  std::vector<double> frequency_hz;
  std::map<aero::Representation, double> impulsive_response_transform;  // per representation
  std::map<aero::Representation, double> lu_resolvent;
  double record_s = 0.0;  // the impulsive responses' last time
  bool agrees = false;
};

// The check frequencies of a grid from `grid.front()` to `grid.back()`: 16, logarithmically
// spaced, up to 12 Hz (or the grid's top when it starts above 12 Hz).
std::vector<double> frequency_check_points(const std::vector<double>& grid);

// The check for `coordinates` of `band`, `kernels` the band's impulsive responses of each
// representation of `representations`, kRecordS long (band_impulse_responses, or a cache of them).
FrequencyResponseCheck check_frequency_response(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                                const std::vector<aero::Representation>& representations,
                                                const std::vector<std::string>& coordinates,
                                                const std::vector<double>& grid, const ImpulseResponses& kernels);

}  // namespace aeroresp::response
