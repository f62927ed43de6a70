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

namespace {

void check_turbulence_frequencies(std::span<const double> f) {
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (!(f[k] > 0.0) || (k > 0 && !(f[k] > f[k - 1]))) {
      throw std::invalid_argument("frequency grid: frequencies must be > 0 and strictly increasing");
    }
  }
}

// The oscillatory roots whose damped frequency lies inside the grid's band, by frequency.
std::vector<CoupledMode> coupled_modes_in_grid(const dynamics::SecondOrderModel& model, std::span<const double> f) {
  std::vector<CoupledMode> modes;
  for (const auto& root : dynamics::system_roots(model)) {
    const double fd = root.imag / (2.0 * std::numbers::pi);
    if (!(root.imag > 0.0) || fd < f.front() || fd > f.back()) continue;
    modes.push_back({root.role + " (" + root.coordinate + ")", fd, root.damping_ratio});
  }
  std::sort(modes.begin(), modes.end(), [](const auto& a, const auto& b) { return a.frequency_hz < b.frequency_hz; });
  return modes;
}

// The PSD tails' decay: the spectrum's exponent plus twice the output's relative degree (0 with
// a wind feedthrough, 1 when the output reads the velocities the forces drive, 2 otherwise).
// The forcing transforms of PP and PWLG decay too, so this is a slow (conservative) bound.
std::vector<double> psd_tail_exponents(const wind::TurbulenceSpectrum& spectrum, double u, const OutputMap& outputs,
                                       const dynamics::LinearSystem& sys) {
  const double input_exponent = spectrum.high_frequency_asymptote(u).exponent;
  const Eigen::MatrixXd direct = outputs.state_rows * sys.G;
  std::vector<double> tail_exponent;
  for (Eigen::Index i = 0; i < outputs.state_rows.rows(); ++i) {
    // An acceleration reads the forces directly (degree 0 at most).
    const bool immediate = outputs.wind_feedthrough[i] != 0.0 || !outputs.acceleration_rows.row(i).isZero(0.0);
    const int degree = immediate ? 0 : (direct.row(i).cwiseAbs().maxCoeff() > 0.0 ? 1 : 2);
    tail_exponent.push_back(input_exponent + 2.0 * degree);
  }
  return tail_exponent;
}

// One representation's frequency responses on the grid and at the coupled modes, its output
// PSDs |H|^2 S_v and their spectral statistics (`response`: the band's grid, input PSD and outputs).
RepresentationSpectra representation_spectra(const dynamics::SecondOrderModel& model, const dynamics::LinearSystem& sys,
                                             const aero::GrowthFunctions& growth, aero::Representation rep,
                                             const BandTurbulenceResponse& response, const std::vector<double>& mode_f,
                                             const std::vector<double>& tail_exponent,
                                             const ForcingTransformOptions& settings) {
  const std::span<const double> f = response.frequency_hz;
  const auto p = response.outputs.state_rows.rows();
  RepresentationSpectra spectra;
  const auto forcing = impulsive_forcing_transform(model, growth, rep, f, settings);
  spectra.frequency_response = frequency_response(sys, response.outputs, forcing, f);
  if (!mode_f.empty()) {
    const auto mode_forcing = impulsive_forcing_transform_direct(model, growth, rep, mode_f, settings);
    spectra.mode_response = frequency_response(sys, response.outputs, mode_forcing, mode_f);
  } else {
    spectra.mode_response = Eigen::MatrixXcd(p, 0);
  }
  spectra.psd.assign(static_cast<std::size_t>(p), std::vector<double>(f.size()));
  for (Eigen::Index i = 0; i < p; ++i) {
    for (std::size_t k = 0; k < f.size(); ++k) {
      spectra.psd[i][k] = std::norm(spectra.frequency_response(i, static_cast<Eigen::Index>(k))) * response.input_psd[k];
    }
    spectra.statistics.push_back(
        statistics::spectral_statistics(f, spectra.psd[i], tail_exponent[static_cast<std::size_t>(i)]));
  }
  return spectra;
}

// H(0): the indicial steady state, x = [z_inf with y0 -> 0; velocities 0 but y0' = the drift rate].
std::vector<std::optional<double>> turbulence_steady_state(const dynamics::SecondOrderModel& model,
                                                           const aero::GrowthFunctions& growth, const OutputMap& outputs) {
  const auto p = outputs.state_rows.rows();
  const auto n = static_cast<Eigen::Index>(model.size());
  const auto ss = dynamics::steady_state(model, growth, aero::WindInput::Step);
  std::vector<std::optional<double>> steady(static_cast<std::size_t>(p), std::nullopt);
  if (ss) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
    x.head(n) = *ss;
    x[0] = 0.0;
    x[n] = (*ss)[0];
    for (Eigen::Index i = 0; i < p; ++i) {
      if (outputs.state_rows(i, 0) != 0.0) continue;  // the drift of y0 has no steady value
      steady[static_cast<std::size_t>(i)] = outputs.state_rows.row(i).dot(x) + outputs.wind_feedthrough[i];
    }
  }
  return steady;
}

}  // namespace

BandTurbulenceResponse band_turbulence_response(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                                const wind::TurbulenceSpectrum& spectrum,
                                                const std::vector<aero::Representation>& reps,
                                                const std::vector<std::string>& coordinates,
                                                std::span<const double> f, const ForcingTransformOptions& settings) {
  spectrum.validate();
  check_turbulence_frequencies(f);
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

  out.modes = coupled_modes_in_grid(model, f);
  std::vector<double> mode_f;
  for (const auto& m : out.modes) mode_f.push_back(m.frequency_hz);
  const std::vector<double> tail_exponent = psd_tail_exponents(spectrum, u, out.outputs, sys);
  for (const auto rep : reps) {
    out.representations.emplace(rep, representation_spectra(model, sys, growth, rep, out, mode_f, tail_exponent, settings));
  }
  out.steady_state = turbulence_steady_state(model, growth, out.outputs);
  return out;
}

}  // namespace aeroresp::response
