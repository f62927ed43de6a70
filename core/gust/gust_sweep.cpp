#include "core/gust/gust_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/gust/single_mode_time_domain.hpp"
#include "core/parameter_error.hpp"
#include <string>

namespace aeroresp::gust {

double single_mode_row_samples(const SingleModeGustModel& model, double wavelength_m, const GustSweepOptions& settings) {
  const double u = model.flow.velocity_mps, omega = model.omega_rad_s;
  double longest_delay_s = 0.0;
  for (const auto& f : model.forces) longest_delay_s = std::max(longest_delay_s, f.delay_s);
  const double gust_frequency = 2.0 * std::numbers::pi * u / wavelength_m;
  const double record_s = longest_delay_s + settings.cycles * wavelength_m / u + 2.0 * 2.0 * std::numbers::pi / omega;
  const double per_period = settings.time_domain ? 400.0 : 24.0;
  return record_s / (2.0 * std::numbers::pi / std::max(gust_frequency, omega)) * per_period;
}

GustSweepRow single_mode_gust_row(const SingleModeGustModel& model, double wavelength_m,
                                  const GustSweepOptions& settings) {
  const double samples = single_mode_row_samples(model, wavelength_m, settings);
  if (!(samples <= kMaxRowSamples)) {
    throw ParameterError("/wavelength_m", "a gust wavelength of " + std::to_string(wavelength_m) + " m needs " +
                                              std::to_string(samples) + " response samples; at most 1e8 (the gust is "
                                              "quasi-static against the mode at such wavelengths)");
  }
  const SinusoidalGust gust{settings.amplitude_mps, wavelength_m, settings.cycles, model.flow.velocity_mps};
  GustSweepRow row;
  row.wavelength_m = wavelength_m;
  row.lb_over_lg = settings.characteristic_length_m / wavelength_m;
  row.gust_frequency_hz = model.flow.velocity_mps / wavelength_m;
  row.generalized_force = max_abs_generalized_force(model.forces, gust);
  const auto osc = model.oscillator();
  const auto loads = modal_gust_loads(model.forces, gust, model.generalized_mass_kg);
  const SinusoidalGustResponse response(osc, loads, gust, settings.entry);
  if (settings.time_domain) {
    const double shortest = 2.0 * std::numbers::pi / std::max(gust.frequency_rad_s(), osc.omega_rad_s);
    const auto h = integrate_single_mode(osc, loads, gust, settings.entry,
                                         response.last_event_s() + 2.0 * std::numbers::pi / osc.omega_rad_s, shortest / 400.0);
    for (std::size_t k = 0; k < h.time_s.size(); ++k) {
      if (std::abs(h.displacement[k]) > row.response.value) row.response = {std::abs(h.displacement[k]), h.time_s[k]};
    }
  } else {
    row.response = response.max_abs_displacement();
  }
  row.at_resonance = std::abs(gust.frequency_rad_s() - osc.omega_rad_s) <= osc.damping_ratio * osc.omega_rad_s;
  return row;
}

std::vector<GustSweepRow> single_mode_gust_sweep(const SingleModeGustModel& model, std::span<const double> wavelengths_m,
                                                 const GustSweepOptions& settings) {
  std::vector<GustSweepRow> rows;
  rows.reserve(wavelengths_m.size());
  for (double l : wavelengths_m) rows.push_back(single_mode_gust_row(model, l, settings));
  return rows;
}

double resonance_wavelength_m(double omega_rad_s, double velocity_mps) {
  return 2.0 * std::numbers::pi * velocity_mps / omega_rad_s;
}

StrouhalNumbers strouhal_numbers(int mode_number, double omega_rad_s, double characteristic_length_m,
                                 double velocity_mps, int count) {
  StrouhalNumbers s;
  s.actual = omega_rad_s / (2.0 * std::numbers::pi) * characteristic_length_m / velocity_mps;
  const bool odd = mode_number % 2 == 1;
  for (int sigma = 1; sigma <= count; ++sigma) {
    s.critical.push_back(odd ? sigma : sigma + 0.5);
    s.optimum.push_back(odd ? sigma + 0.5 : sigma);
  }
  return s;
}

ExtremeWavelengths extreme_force_wavelengths(const std::vector<GustSweepRow>& rows) {
  ExtremeWavelengths out;
  double largest = 0.0;
  for (const auto& r : rows) largest = std::max(largest, r.generalized_force.value);
  const double tol = 1e-9 * largest;
  // Runs of equal values (the force is flat where a single-end transient is the largest load,
  // e.g. in the valleys of eq. 5.4) collapse to their middle row.
  struct Point {
    std::size_t first, last;
    double value;
  };
  std::vector<Point> points;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double v = rows[i].generalized_force.value;
    if (!points.empty() && std::abs(v - points.back().value) <= tol) {
      points.back().last = i;
    } else {
      points.push_back({i, i, v});
    }
  }
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const double f0 = points[k - 1].value, f1 = points[k].value, f2 = points[k + 1].value;
    const bool peak = f1 > f0 && f1 > f2, valley = f1 < f0 && f1 < f2;
    if (!peak && !valley) continue;
    const std::size_t a = points[k].first, b = points[k].last;
    double s = 0.5 * (1.0 / rows[a].wavelength_m + 1.0 / rows[b].wavelength_m);
    if (a == b) {
      // Vertex of the parabola through the row and its neighbours, in s = 1/L_g.
      const double s0 = 1.0 / rows[a - 1].wavelength_m, s1 = 1.0 / rows[a].wavelength_m, s2 = 1.0 / rows[a + 1].wavelength_m;
      const double d01 = (f1 - f0) / (s1 - s0), d12 = (f2 - f1) / (s2 - s1), curvature = (d12 - d01) / (s2 - s0);
      if (curvature != 0.0) {
        const double vertex = 0.5 * (s0 + s1) - 0.5 * d01 / curvature;
        if ((vertex - s0) * (vertex - s2) <= 0.0) s = vertex;
      }
    }
    (peak ? out.max : out.min).push_back(1.0 / s);
  }
  return out;
}

}  // namespace aeroresp::gust
