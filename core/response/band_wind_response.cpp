#include "core/response/band_wind_response.hpp"

#include "core/parameter_error.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/response/band_kernel_bank.hpp"
#include "core/response/duhamel_convolution.hpp"
#include "core/response/output_kernel.hpp"

namespace aeroresp::response {

double settle_time_s(const std::vector<double>& kernel, double dt, double settle_fraction) {
  double peak = 0.0;
  for (double x : kernel) peak = std::max(peak, std::abs(x));
  for (std::size_t k = kernel.size(); k-- > 0;) {
    if (std::abs(kernel[k]) > settle_fraction * peak) return k * dt;
  }
  return 0.0;
}

double settle_time_s(const SampledKernel& kernel, double dt, double settle_fraction) {
  const double own = settle_time_s(kernel.samples, dt, settle_fraction);
  return kernel.rate_samples.empty() ? own : std::max(own, settle_time_s(kernel.rate_samples, dt, settle_fraction));
}

BandWindow band_window(const vehicle::VehicleBand& band) {
  if (band.wind_window) {
    return {band.wind_window->altitude_from_m, band.wind_window->altitude_to_m, band.wind_window->response_increment_m};
  }
  const double half = 7.5 * band.velocity_mps;
  return {band.altitude_m - half, band.altitude_m + half, 12.5};
}

ConvolutionGrid convolution_grid(const vehicle::VehicleBand& band, const BandWindow& w, const wind::WindProfile& wind,
                                 double max_step_s) {
  return convolution_grid(band, w, wind.min_altitude_m(), max_step_s);
}

ConvolutionGrid convolution_grid(const vehicle::VehicleBand& band, const BandWindow& w, double start_altitude_m,
                                 double max_step_s) {
  ConvolutionGrid g;
  g.map = {start_altitude_m, band.velocity_mps};
  // When the increment divides the wind table's spacing (Table II's 12.5 m and 8.33 = 25/3 m
  // do 25 m) the table's kinks fall on even samples too, which keeps Simpson fourth order.
  const double increment_s = w.response_increment_m / band.velocity_mps;
  const int half_steps = std::max(1, static_cast<int>(std::ceil(increment_s / (2.0 * max_step_s))));
  g.step_s = increment_s / (2.0 * half_steps);
  g.samples = static_cast<std::size_t>(std::floor(g.map.time_s(w.to_m) / g.step_s + 1e-9)) + 1;
  g.stride = static_cast<std::size_t>(2 * half_steps);
  g.first = static_cast<std::size_t>(std::ceil(g.map.time_s(w.from_m) / (g.stride * g.step_s) - 1e-9)) * g.stride;
  return g;
}

std::vector<std::size_t> ConvolutionGrid::window_samples() const {
  std::vector<std::size_t> k;
  for (std::size_t i = first; i < samples; i += stride) k.push_back(i);
  return k;
}

double record_duration_s(const vehicle::VehicleBand& band, const wind::WindProfile& wind) {
  return (band_window(band).to_m - wind.min_altitude_m()) / band.velocity_mps;
}

ImpulseResponses band_impulse_responses(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                        const std::vector<aero::Representation>& reps, double duration_s,
                                        const WindResponseOptions& settings) {
  const auto model = dynamics::assemble_equations_of_motion(band, vehicle.body);
  const auto sys = model.state_space();
  const aero::GrowthFunctions growth = dynamics::band_growth_functions(vehicle, band);
  auto kernel_settings = settings.kernel;
  kernel_settings.duration_s = duration_s;
  dynamics::QuadraticHoldCache steps(sys);  // one exponential per distinct step for every representation
  ImpulseResponses out;
  for (const auto rep : reps) {
    out.emplace(rep,
                dynamics::gust_entry_response(model, sys, growth, rep, aero::WindInput::Impulse, kernel_settings, &steps));
  }
  return out;
}

void require_band_wind_inputs(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                              const wind::WindProfile& wind, const std::vector<std::string>& coordinates) {
  const BandWindow w = band_window(band);
  if (wind.min_altitude_m() > w.from_m || wind.max_altitude_m() < w.to_m) {
    std::ostringstream msg;
    msg << "the wind covers " << wind.min_altitude_m() << "-" << wind.max_altitude_m() << " m but band "
        << band.flight_time_s << " s needs " << w.from_m << "-" << w.to_m << " m";
    throw ParameterError("/wind", msg.str());
  }
  const auto model = dynamics::model_outline(band);  // naming an output reads no matrix
  for (std::size_t c = 0; c < coordinates.size(); ++c) {
    if (const auto problem = coordinate_problem(model, band, vehicle.stations, coordinates[c])) {
      throw ParameterError("/coordinates/" + std::to_string(c), *problem);
    }
  }
}

BandWindResponse band_wind_response(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                    const wind::WindProfile& wind, const std::vector<aero::Representation>& reps,
                                    const std::vector<std::string>& coordinates, const WindResponseOptions& settings,
                                    const ImpulseResponses* cached) {
  require_band_wind_inputs(vehicle, band, wind, coordinates);
  const BandWindow w = band_window(band);
  ImpulseResponses computed;
  if (cached == nullptr) {
    const auto grid = convolution_grid(band, w, wind, settings.max_step_s);
    computed = band_impulse_responses(vehicle, band, reps, static_cast<double>(grid.samples - 1) * grid.step_s + 1e-9,
                                      settings);
    cached = &computed;
  }
  // One wind through the route of an ensemble (band_kernel_bank.hpp): the same Simpson sums.
  BandKernelBank bank(vehicle, band, reps, coordinates, settings, *cached, wind.min_altitude_m());
  return bank.respond(wind);
}

}  // namespace aeroresp::response
