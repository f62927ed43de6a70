#include "core/frequency_domain/turbulence_response.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "core/dynamics/gust_entry_response.hpp"
#include "core/parameter_error.hpp"
#include "core/frequency_domain/frequency_response.hpp"

namespace aeroresp::response {

std::vector<double> frequency_grid(double from, double to, std::size_t count, bool logarithmic) {
  // Paths relative to the grid's parameters (a turbulence job's "frequency_hz").
  require_parameter(from > 0.0 && std::isfinite(from), "/from", "frequency grid: from must be a finite number > 0");
  require_parameter(to > from && std::isfinite(to), "/to", "frequency grid: to must be finite and exceed from");
  require_parameter(count >= 3, "/count", "frequency grid: need at least 3 frequencies");
  std::vector<double> f(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double s = static_cast<double>(k) / static_cast<double>(count - 1);
    f[k] = logarithmic ? from * std::pow(to / from, s) : from + (to - from) * s;
  }
  f.back() = to;
  return f;
}

BandTurbulenceResponse band_turbulence_response(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                                const wind::TurbulenceSpectrum& spectrum,
                                                const std::vector<aero::Representation>& reps,
                                                const std::vector<std::string>& coordinates,
                                                std::span<const double> f, const ForcingTransformOptions& settings) {
  spectrum.validate();
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (!(f[k] > 0.0) || (k > 0 && !(f[k] > f[k - 1]))) {
      throw std::invalid_argument("frequency grid: frequencies must be > 0 and strictly increasing");
    }
  }
  BandTurbulenceResponse out;
  out.flight_time_s = band.flight_time_s;
  out.altitude_m = band.altitude_m;
  out.velocity_mps = band.velocity_mps;
  out.spectrum = spectrum;
  out.frequency_hz.assign(f.begin(), f.end());
  const double u = band.velocity_mps;
  for (double x : f) out.input_psd.push_back(spectrum.temporal_psd(x, u));

  const auto model = dynamics::assemble_equations_of_motion(band, vehicle.body);
  const auto sys = model.state_space();
  const aero::GrowthFunctions growth = dynamics::band_growth_functions(vehicle, band);
  out.outputs = output_map(model, band, coordinates, vehicle.stations);
  const auto p = out.outputs.state_rows.rows();

  std::vector<double> mode_f;
  for (const auto& root : dynamics::system_roots(model)) {
    const double fd = root.imag / (2.0 * std::numbers::pi);
    if (!(root.imag > 0.0) || fd < f.front() || fd > f.back()) continue;
    out.modes.push_back({root.role + " (" + root.coordinate + ")", fd, root.damping_ratio});
  }
  std::sort(out.modes.begin(), out.modes.end(), [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
  for (const auto& m : out.modes) mode_f.push_back(m.frequency_hz);

  // The PSD tails' decay: the spectrum's exponent plus twice the output's relative degree (0 with
  // a wind feedthrough, 1 when the output reads the velocities the forces drive, 2 otherwise).
  // The forcing transforms of PP and PWLG decay too, so this is a slow (conservative) bound.
  const double input_exponent = spectrum.high_frequency_asymptote(u).exponent;
  const Eigen::MatrixXd direct = out.outputs.state_rows * sys.G;
  std::vector<double> tail_exponent;
  for (Eigen::Index i = 0; i < p; ++i) {
    // An acceleration reads the forces directly (degree 0 at most).
    const bool immediate = out.outputs.wind_feedthrough[i] != 0.0 || !out.outputs.acceleration_rows.row(i).isZero(0.0);
    const int degree = immediate ? 0 : (direct.row(i).cwiseAbs().maxCoeff() > 0.0 ? 1 : 2);
    tail_exponent.push_back(input_exponent + 2.0 * degree);
  }
  for (const auto rep : reps) {
    RepresentationSpectra r;
    const auto forcing = impulsive_forcing_transform(model, growth, rep, f, settings);
    r.frequency_response = frequency_response(sys, out.outputs, forcing, f);
    if (!mode_f.empty()) {
      const auto mode_forcing = impulsive_forcing_transform_direct(model, growth, rep, mode_f, settings);
      r.mode_response = frequency_response(sys, out.outputs, mode_forcing, mode_f);
    } else {
      r.mode_response = Eigen::MatrixXcd(p, 0);
    }
    r.psd.assign(static_cast<std::size_t>(p), std::vector<double>(f.size()));
    for (Eigen::Index i = 0; i < p; ++i) {
      for (std::size_t k = 0; k < f.size(); ++k) r.psd[i][k] = std::norm(r.frequency_response(i, static_cast<Eigen::Index>(k))) * out.input_psd[k];
      r.statistics.push_back(statistics::spectral_statistics(f, r.psd[i], tail_exponent[static_cast<std::size_t>(i)]));
    }
    out.representations.emplace(rep, std::move(r));
  }

  // H(0): the indicial steady state, x = [z_inf with y0 -> 0; velocities 0 but y0' = the drift rate].
  const auto n = static_cast<Eigen::Index>(model.size());
  const auto ss = dynamics::steady_state(model, growth, aero::WindInput::Step);
  out.steady_state.assign(static_cast<std::size_t>(p), std::nullopt);
  if (ss) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
    x.head(n) = *ss;
    x[0] = 0.0;
    x[n] = (*ss)[0];
    for (Eigen::Index i = 0; i < p; ++i) {
      if (out.outputs.state_rows(i, 0) != 0.0) continue;  // the drift of y0 has no steady value
      out.steady_state[static_cast<std::size_t>(i)] = out.outputs.state_rows.row(i).dot(x) + out.outputs.wind_feedthrough[i];
    }
  }
  return out;
}

}  // namespace aeroresp::response
