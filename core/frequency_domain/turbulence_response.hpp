#pragma once
// Responses of one band to continuous turbulence: the lateral component, frozen and
// convected at the band velocity, with penetration and lift growth exact through the
// transformed impulsive growth functions; for each representation the frequency responses
// H(f) of the outputs, their PSDs |H|^2 S_v and the spectral statistics, plus H at the coupled
// modes' frequencies and H(0), the indicial steady state.

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/aero/growth_functions.hpp"
#include "core/dynamics/modal_analysis.hpp"
#include "core/frequency_domain/forcing_transform.hpp"
#include "core/response/output_coordinates.hpp"
#include "core/statistics/spectral_statistics.hpp"
#include "core/vehicle/vehicle.hpp"
#include "core/wind/turbulence_spectrum.hpp"

namespace aeroresp::response {

struct CoupledMode {
  std::string label;      // "<role> (<dominant coordinate>)"
  double frequency_hz = 0.0;  // damped: Im(lambda) / 2 pi, where the resonance peaks
  double damping_ratio = 0.0;
};

struct RepresentationSpectra {
  Eigen::MatrixXcd frequency_response;                    // outputs x frequencies
  Eigen::MatrixXcd mode_response;                         // outputs x coupled modes
  std::vector<std::vector<double>> psd;                   // [output][frequency]
  std::vector<statistics::SpectralStatistics> statistics; // per output
};

struct BandTurbulenceResponse {
  double flight_time_s = 0.0, altitude_m = 0.0, velocity_mps = 0.0;
  wind::TurbulenceSpectrum spectrum;
  std::vector<double> frequency_hz;
  std::vector<double> input_psd;  // S_v(f), (m/s)^2/Hz
  OutputMap outputs;
  std::vector<CoupledMode> modes;  // oscillatory roots inside the grid's band, by frequency
  std::map<aero::Representation, RepresentationSpectra> representations;
  // H(0) of each output = its indicial steady state (CR-326 Tables XI, XII); empty for an output
  // that drifts (y0) or when the steady system is singular.
  std::vector<std::optional<double>> steady_state;
};

// Throws std::invalid_argument for an unknown coordinate or a bad spectrum or grid.
BandTurbulenceResponse band_turbulence_response(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                                                const wind::TurbulenceSpectrum& spectrum,
                                                const std::vector<aero::Representation>& representations,
                                                const std::vector<std::string>& coordinates,
                                                std::span<const double> frequency_hz,
                                                const ForcingTransformOptions& settings = {});

// A frequency grid from `from` to `to` (> from > 0) with `count` (>= 3) points, log- or
// linearly spaced.
// Throws ParameterError at "/from", "/to" or "/count" unless 0 < from < to (finite) and count >= 3.
std::vector<double> frequency_grid(double from_hz, double to_hz, std::size_t count, bool logarithmic);

}  // namespace aeroresp::response
