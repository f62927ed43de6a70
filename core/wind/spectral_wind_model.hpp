#pragma once
// Seeded synthetic wind profiles with Jimsphere-like small-scale structure (docs/physics/winds.md):
// a smooth jet-stream mean plus a Gaussian random field built as a sum of random-phase sinusoids
// whose variances follow a vertical-wavenumber spectrum, E(k) ~ k^-3 (the saturated
// gravity-wave "shear" range) at wavelengths above a transition and k^-5/3 (turbulence) below.
// Deterministic from the seed on every platform: splitmix64 and Box-Muller, no <random>
// distributions (their output differs between standard libraries).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/wind/synthetic_winds.hpp"
#include "core/wind/wind_profile.hpp"

namespace aeroresp::wind {

// background + A J(h), J an asymmetric Gaussian: exp(-(h - h_p)^2 / (2 w^2)) with w = width_below_m
// under the peak and width_above_m over it (smooth, zero slope at the peak). A is not given: it
// is solved so that the *total* profile (mean plus structure) peaks at peak_mps.
struct JetStreamShape {
  double peak_mps = 0.0;          // the peak of the total profile
  double peak_altitude_m = 0.0;   // where it is (a grid altitude, or the nearest one is used)
  double background_mps = 0.0;    // the mean far from the jet
  double width_below_m = 4000.0;  // Gaussian standard deviation below the peak
  double width_above_m = 2500.0;  // and above
};

// One-sided spectrum in k = 1/wavelength (cycles/m), band-limited to
// [1/longest_wavelength_m, 1/shortest_wavelength_m] and scaled so that the ensemble rms of the
// structure is rms_mps:  E(k) = C (k/k_t)^-3 for k <= k_t, C (k/k_t)^-5/3 above, k_t =
// 1/transition_wavelength_m.
struct ShearSpectrum {
  double rms_mps = 2.5;
  double longest_wavelength_m = 5000.0;
  double transition_wavelength_m = 150.0;
  double shortest_wavelength_m = 60.0;  // > 2 grid steps: resolved by the table
  int components = 300;                 // log-spaced wavenumber bins, one sinusoid each
  // The calibrated form (docs/physics/wind-shear-calibration.md). structure_exponent p > 0
  // replaces the two ranges by one power law E(k) = C k^-(1 + 2p) across the band, whose rms
  // wind change over a layer dh grows as dh^p (Fichtl 1972: p = 0.7 below 1 km). shear_rms_mps
  // > 0 sets the amplitude instead of rms_mps: C is chosen so that the ensemble rms wind change
  // over shear_interval_m is shear_rms_mps. Both 0: the two-range spectrum scaled by rms_mps.
  double structure_exponent = 0.0;
  double shear_rms_mps = 0.0;
  double shear_interval_m = 1000.0;

  // E(k) before the rms scaling (C = 1), 0 outside the band.
  double unscaled_density(double k_per_m) const;
};

struct SpectralWindModel {
  std::uint64_t seed = 0;
  AltitudeGrid grid;  // uniform: (to_m - from_m) must be a whole number of steps
  JetStreamShape jet;
  ShearSpectrum spectrum;
  std::string component = "W-E";
  // The realization is a stationary field, so shifting it in altitude gives an equally likely
  // sample; the first shift 0, step, 2 step, ... (up to this) for which the total profile has
  // its single maximum at the peak altitude is used.
  double max_realization_shift_m = 20000.0;
};

struct SpectralWindRealization {
  WindProfile profile;                  // mean + perturbation on the grid
  std::vector<double> mean_mps;         // background + A J(h)
  std::vector<double> perturbation_mps; // the random structure
  double jet_amplitude_mps = 0.0;       // A
  double realization_shift_m = 0.0;     // the shift chosen
};

// Throws std::invalid_argument naming the parameter for bad inputs, and when no shift within
// max_realization_shift_m puts the peak at the peak altitude (a jet too broad for the rms).
SpectralWindRealization realize_spectral_wind(const SpectralWindModel& model);
WindProfile spectral_wind_profile(const SpectralWindModel& model);

// Every check realize_spectral_wind makes before it draws (ParameterError naming the field), in
// time independent of the grid and the components: what a submission checks without generating.
void validate_spectral_wind_model(const SpectralWindModel& model);

// An upper bound of what realize_spectral_wind does: the sinusoid updates of the field (components
// x grid points, and the shifted points when the first 64 shifts fail) and the doubles it holds.
struct SpectralWindCost {
  double sinusoid_updates = 0.0;
  double peak_checks = 0.0;  // grid points compared over every shift tried
  double doubles = 0.0;      // held at once
};
SpectralWindCost spectral_wind_cost(const SpectralWindModel& model);

// The ensemble rms wind change over a layer of thickness dh_m of the model's structure,
// sqrt(2 sum sigma_i^2 (1 - cos 2 pi k_i dh)), for the wavenumbers and variances the model's seed
// draws (the expectation over the Gaussian coefficients, not one realization's value).
double spectral_shear_rms_mps(const SpectralWindModel& model, double dh_m);

// The generator, exposed for tests: splitmix64 (Steele, Lea & Flood 2014) ...
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  // Steele, Lea & Flood, "Fast splittable pseudorandom number generators" (OOPSLA 2014).
  std::uint64_t next() { return mix(state_ += kGoldenGamma); }
  // The output function of a state: what next() returns once the state has been advanced.
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state() const { return state_; }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // in [0, 1), 53 random bits
  // Skips `draws` draws: the state is a counter, so this is where `draws` next() calls leave it.
  void discard(std::uint64_t draws) { state_ += draws * kGoldenGamma; }
  static constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ULL;
 private:
  std::uint64_t state_;
};
// ... and Box-Muller: two independent standard normals from two uniforms.
struct NormalPair {
  double first;
  double second;
};
NormalPair box_muller(SplitMix64& rng);

}  // namespace aeroresp::wind
