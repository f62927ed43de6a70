#include "core/wind/synthetic_winds.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/parameter_error.hpp"

namespace aeroresp::wind {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxGridPoints = 2.0e6;

void require_finite_parameter(double value, const char* name) {
  if (!std::isfinite(value)) throw ParameterError("/" + std::string(name), std::string(name) + " must be a finite number");
}

void require_positive(double value, const char* name) {
  require_finite_parameter(value, name);
  if (!(value > 0.0)) throw ParameterError("/" + std::string(name), std::string(name) + " must be > 0");
}

void require_cycles(int cycles) {
  if (cycles < 1) throw ParameterError("/cycles", "cycles must be >= 1");
  if (cycles > 1000000) throw ParameterError("/cycles", "cycles must be <= 1000000");
}

// Builders share the grid and the "W-E" name; the gap limit follows the grid so that a coarse
// grid asked for explicitly is not rejected as a hole in the data.
template <typename Wind>
WindProfile tabulate(const AltitudeGrid& grid, Wind&& wind) {
  auto altitudes = grid.altitudes_m();
  std::vector<double> winds;
  winds.reserve(altitudes.size());
  for (double h : altitudes) winds.push_back(wind(h));
  return WindProfile(std::move(altitudes), std::move(winds), "W-E", std::max(kDefaultMaxGapM, grid.step_m));
}

// 0 -> 1 over s in [0, 1] with zero slope at both ends.
double half_cosine_ramp(double s) { return s >= 1.0 ? 1.0 : 0.5 * (1.0 - std::cos(std::numbers::pi * s)); }

}  // namespace

std::vector<double> AltitudeGrid::altitudes_m() const {
  require_finite_parameter(from_m, "from_m");
  require_finite_parameter(to_m, "to_m");
  require_positive(step_m, "step_m");
  if (!(to_m > from_m)) throw ParameterError("/to_m", "to_m must be greater than from_m");
  const double intervals = (to_m - from_m) / step_m;
  if (intervals + 1.0 > kMaxGridPoints) {
    throw ParameterError("/step_m", "step_m is too small: the grid would have more than 2,000,000 points");
  }
  // Multiply rather than accumulate, so long grids land on round altitudes; a last step shorter
  // than 1e-6 of step_m is absorbed into to_m.
  const auto whole = static_cast<std::size_t>(std::floor(intervals + 1e-6));
  std::vector<double> h;
  h.reserve(whole + 2);
  for (std::size_t i = 0; i <= whole; ++i) h.push_back(from_m + static_cast<double>(i) * step_m);
  if (to_m - h.back() > 1e-6 * step_m) {
    h.push_back(to_m);
  } else {
    h.back() = to_m;
  }
  return h;
}

WindProfile sinusoidal_gust(const AltitudeGrid& grid, double steady_mps, double amplitude_mps, double wavelength_m,
                            double start_altitude_m, int cycles) {
  require_finite_parameter(steady_mps, "steady_mps");
  require_finite_parameter(amplitude_mps, "amplitude_mps");
  require_positive(wavelength_m, "wavelength_m");
  require_finite_parameter(start_altitude_m, "start_altitude_m");
  require_cycles(cycles);
  const double end_m = start_altitude_m + cycles * wavelength_m;
  return tabulate(grid, [&](double h) {
    if (h < start_altitude_m || h > end_m) return steady_mps;
    return steady_mps + amplitude_mps * std::sin(kTwoPi * (h - start_altitude_m) / wavelength_m);
  });
}

WindProfile one_minus_cosine_gust(const AltitudeGrid& grid, double peak_mps, double length_m,
                                  double start_altitude_m) {
  require_finite_parameter(peak_mps, "peak_mps");
  require_positive(length_m, "length_m");
  require_finite_parameter(start_altitude_m, "start_altitude_m");
  return tabulate(grid, [&](double h) {
    const double s = (h - start_altitude_m) / length_m;
    if (s < 0.0 || s > 1.0) return 0.0;
    return 0.5 * peak_mps * (1.0 - std::cos(kTwoPi * s));
  });
}

WindProfile quasi_square_wave_gust(const AltitudeGrid& grid, double amplitude_mps, double wavelength_m,
                                   double start_altitude_m, int cycles, double ramp_fraction) {
  require_finite_parameter(amplitude_mps, "amplitude_mps");
  require_positive(wavelength_m, "wavelength_m");
  require_finite_parameter(start_altitude_m, "start_altitude_m");
  require_cycles(cycles);
  require_positive(ramp_fraction, "ramp_fraction");
  if (ramp_fraction > 1.0) throw ParameterError("/ramp_fraction", "ramp_fraction must be <= 1 (a ramp fills at most a half wave)");
  const double half_wave_m = 0.5 * wavelength_m;
  const double ramp_m = ramp_fraction * half_wave_m;
  const int half_waves = 2 * cycles;
  // Level of half wave n: +1, -1, +1, ...; 0 before the first and after the last.
  const auto level = [&](int n) { return (n < 0 || n >= half_waves) ? 0.0 : (n % 2 == 0 ? 1.0 : -1.0); };
  return tabulate(grid, [&](double h) {
    const double x = h - start_altitude_m;
    if (x < 0.0) return 0.0;
    // Each half wave opens with the ramp from the previous level to its own.
    const int n = static_cast<int>(std::min(std::floor(x / half_wave_m), static_cast<double>(half_waves)));
    const double into_m = x - n * half_wave_m;
    const double from = level(n - 1);
    const double to = level(n);
    return amplitude_mps * (from + (to - from) * half_cosine_ramp(into_m / ramp_m));
  });
}

WindProfile step_wind(const AltitudeGrid& grid, double magnitude_mps, double start_altitude_m) {
  require_finite_parameter(magnitude_mps, "magnitude_mps");
  require_finite_parameter(start_altitude_m, "start_altitude_m");
  return tabulate(grid, [&](double h) { return h >= start_altitude_m ? magnitude_mps : 0.0; });
}

}  // namespace aeroresp::wind
