#include "core/wind/spectral_wind_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "core/parameter_error.hpp"

namespace aeroresp::wind {
namespace {

constexpr double kTwoPiSpectral = 2.0 * std::numbers::pi;

// The job's model object is flat: "spectrum.rms_mps" is its "/rms_mps".
std::string path_of(const std::string& name) { return "/" + name.substr(name.find('.') + 1); }

void require_positive_field(double value, const std::string& name) {
  if (!std::isfinite(value) || !(value > 0.0)) throw ParameterError(path_of(name), name + " must be a finite number > 0");
}

void require_finite_field(double value, const std::string& name) {
  if (!std::isfinite(value)) throw ParameterError(path_of(name), name + " must be a finite number");
}

void validate(const SpectralWindModel& model) {
  const auto& spectrum = model.spectrum;
  require_positive_field(spectrum.rms_mps, "spectrum.rms_mps");
  require_positive_field(spectrum.longest_wavelength_m, "spectrum.longest_wavelength_m");
  require_positive_field(spectrum.transition_wavelength_m, "spectrum.transition_wavelength_m");
  require_positive_field(spectrum.shortest_wavelength_m, "spectrum.shortest_wavelength_m");
  if (!(spectrum.shortest_wavelength_m < spectrum.longest_wavelength_m)) {
    throw ParameterError("/shortest_wavelength_m", "spectrum.shortest_wavelength_m must be below spectrum.longest_wavelength_m");
  }
  if (!(spectrum.shortest_wavelength_m > 2.0 * model.grid.step_m)) {
    throw ParameterError("/shortest_wavelength_m", "spectrum.shortest_wavelength_m must exceed two grid steps (the table's Nyquist wavelength)");
  }
  if (!std::isfinite(spectrum.structure_exponent) || spectrum.structure_exponent < 0.0 || !(spectrum.structure_exponent < 1.0)) {
    throw ParameterError("/structure_exponent", "spectrum.structure_exponent must be a finite number in [0, 1) (0: the two-range spectrum)");
  }
  if (!std::isfinite(spectrum.shear_rms_mps) || spectrum.shear_rms_mps < 0.0) {
    throw ParameterError("/shear_rms_mps", "spectrum.shear_rms_mps must be a finite number >= 0 (0: the amplitude is rms_mps)");
  }
  require_positive_field(spectrum.shear_interval_m, "spectrum.shear_interval_m");
  if (spectrum.components < 1 || spectrum.components > 100000) {
    throw ParameterError("/components", "spectrum.components must be between 1 and 100000");
  }
  const auto& jet = model.jet;
  require_finite_field(jet.peak_mps, "jet.peak_mps");
  require_finite_field(jet.peak_altitude_m, "jet.peak_altitude_m");
  require_finite_field(jet.background_mps, "jet.background_mps");
  require_positive_field(jet.width_below_m, "jet.width_below_m");
  require_positive_field(jet.width_above_m, "jet.width_above_m");
  if (!(jet.peak_mps > jet.background_mps)) throw ParameterError("/peak_mps", "jet.peak_mps must exceed jet.background_mps");
  if (!(jet.peak_altitude_m >= model.grid.from_m && jet.peak_altitude_m <= model.grid.to_m)) {
    throw ParameterError("/peak_altitude_m", "jet.peak_altitude_m must lie within the grid (from_m to to_m)");
  }
  if (!std::isfinite(model.max_realization_shift_m) || model.max_realization_shift_m < 0.0) {
    throw ParameterError("/max_realization_shift_m", "max_realization_shift_m must be a finite number >= 0");
  }
}

// The model's sinusoids: per bin m = 0..M-1, one uniform for the wavenumber's place in its bin,
// then one Box-Muller pair for the cosine and sine coefficients (the draw order is the seed's).
struct DrawnSpectrum {
  std::vector<double> k, a, b, variance;  // variance: before the amplitude scaling
  double scale = 1.0;                     // multiplies every variance
};

DrawnSpectrum draw_spectrum(const SpectralWindModel& model) {
  const auto& spectrum = model.spectrum;
  const double k_lo = 1.0 / spectrum.longest_wavelength_m;
  const double k_hi = 1.0 / spectrum.shortest_wavelength_m;
  const double log_ratio = std::log(k_hi / k_lo);
  const auto edge = [&](int i) { return k_lo * std::exp(log_ratio * i / spectrum.components); };

  SplitMix64 rng(model.seed);
  DrawnSpectrum drawn;
  drawn.k.resize(spectrum.components), drawn.a.resize(spectrum.components), drawn.b.resize(spectrum.components);
  drawn.variance.resize(spectrum.components);
  double total_variance = 0.0;
  for (int i = 0; i < spectrum.components; ++i) {
    const double lo = edge(i);
    const double width = edge(i + 1) - lo;
    drawn.k[i] = lo + rng.uniform() * width;  // jitter: no common period among the sinusoids
    const NormalPair g = box_muller(rng);
    drawn.a[i] = g.first;
    drawn.b[i] = g.second;
    drawn.variance[i] = spectrum.unscaled_density(drawn.k[i]) * width;
    total_variance += drawn.variance[i];
  }
  // Scale the spectrum (not the realization) to the stated amplitude: each term a cos + b sin
  // has ensemble variance sigma_i^2, so the field's is the sum, and its mean-square change over
  // dh is 2 sum sigma_i^2 (1 - cos 2 pi k_i dh).
  if (spectrum.shear_rms_mps > 0.0) {
    double structure = 0.0;
    for (int i = 0; i < spectrum.components; ++i) {
      structure += 2.0 * drawn.variance[i] * (1.0 - std::cos(kTwoPiSpectral * drawn.k[i] * spectrum.shear_interval_m));
    }
    drawn.scale = spectrum.shear_rms_mps * spectrum.shear_rms_mps / structure;
  } else {
    drawn.scale = spectrum.rms_mps * spectrum.rms_mps / total_variance;
  }
  return drawn;
}

// The random field on x_j = j step (j < count), measured from the grid's base so that phases
// stay well conditioned.
std::vector<double> random_field(const SpectralWindModel& model, std::size_t count) {
  const auto& spectrum = model.spectrum;
  const DrawnSpectrum drawn = draw_spectrum(model);
  const auto& k = drawn.k;
  const auto& a = drawn.a;
  const auto& b = drawn.b;
  const auto& variance = drawn.variance;
  const double scale = drawn.scale;
  std::vector<double> field(count, 0.0);
  // cos and sin of omega j by rotation, re-anchored on the exact values every kAnchor points:
  // an ensemble's generator spent three quarters of its time in sincos; the rounding of the
  // rotation stays below 1e-14 between anchors. A rotation is a chain of dependent products,
  // so kGroup components turn side by side (independent chains), each point still summing
  // the components in their order: the same field, bit for bit, as one component at a time.
  constexpr std::size_t kAnchor = 64;
  constexpr int kGroup = 8;
  for (int first = 0; first < spectrum.components; first += kGroup) {
    const int group = std::min(kGroup, spectrum.components - first);
    double ca[kGroup] = {}, cb[kGroup] = {}, omega[kGroup] = {}, cos_step[kGroup] = {}, sin_step[kGroup] = {};
    for (int g = 0; g < group; ++g) {
      const int i = first + g;
      const double sigma = std::sqrt(variance[i] * scale);
      ca[g] = sigma * a[i];
      cb[g] = sigma * b[i];
      omega[g] = kTwoPiSpectral * k[i] * model.grid.step_m;
      cos_step[g] = std::cos(omega[g]);
      sin_step[g] = std::sin(omega[g]);
    }
    for (std::size_t start = 0; start < count; start += kAnchor) {
      double c[kGroup] = {}, sn[kGroup] = {};
      for (int g = 0; g < group; ++g) {
        c[g] = std::cos(omega[g] * static_cast<double>(start));
        sn[g] = std::sin(omega[g] * static_cast<double>(start));
      }
      const std::size_t end = std::min(count, start + kAnchor);
      if (group == kGroup) {
        // The group's rotations element by element in packed arithmetic; the sum in order.
        using Lanes = Eigen::Array<double, kGroup, 1>;
        const Lanes lane_ca = Eigen::Map<const Lanes>(ca), lane_cb = Eigen::Map<const Lanes>(cb);
        const Lanes lane_cos = Eigen::Map<const Lanes>(cos_step), lane_sin = Eigen::Map<const Lanes>(sin_step);
        Lanes lane_c = Eigen::Map<const Lanes>(c), lane_sn = Eigen::Map<const Lanes>(sn);
        for (std::size_t j = start; j < end; ++j) {
          const Lanes term = lane_ca * lane_c + lane_cb * lane_sn;
          double sum = field[j];
          for (int g = 0; g < kGroup; ++g) sum += term[g];
          field[j] = sum;
          const Lanes next_c = lane_c * lane_cos - lane_sn * lane_sin;
          lane_sn = lane_sn * lane_cos + lane_c * lane_sin;
          lane_c = next_c;
        }
      } else {
        for (int g = 0; g < group; ++g) {
          for (std::size_t j = start; j < end; ++j) {
            field[j] += ca[g] * c[g] + cb[g] * sn[g];
            const double next_c = c[g] * cos_step[g] - sn[g] * sin_step[g];
            sn[g] = sn[g] * cos_step[g] + c[g] * sin_step[g];
            c[g] = next_c;
          }
        }
      }
    }
  }
  return field;
}

double jet_shape(const JetStreamShape& jet, double h) {
  const double w = h < jet.peak_altitude_m ? jet.width_below_m : jet.width_above_m;
  const double d = (h - jet.peak_altitude_m) / w;
  return std::exp(-0.5 * d * d);
}

}  // namespace

NormalPair box_muller(SplitMix64& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]: the logarithm stays finite
  const double u2 = rng.uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  return {r * std::cos(kTwoPiSpectral * u2), r * std::sin(kTwoPiSpectral * u2)};
}

double ShearSpectrum::unscaled_density(double k_per_m) const {
  if (k_per_m < 1.0 / longest_wavelength_m || k_per_m > 1.0 / shortest_wavelength_m) return 0.0;
  const double ratio = k_per_m * transition_wavelength_m;  // k / k_t
  if (structure_exponent > 0.0) return std::pow(ratio, -(1.0 + 2.0 * structure_exponent));
  return ratio <= 1.0 ? std::pow(ratio, -3.0) : std::pow(ratio, -5.0 / 3.0);
}

void validate_spectral_wind_model(const SpectralWindModel& model) {
  validate(model);
  // AltitudeGrid::altitudes_m's checks, without building the grid.
  const AltitudeGrid& grid = model.grid;
  if (!std::isfinite(grid.from_m)) throw ParameterError("/from_m", "from_m must be finite");
  if (!std::isfinite(grid.to_m)) throw ParameterError("/to_m", "to_m must be finite");
  if (!(grid.step_m > 0.0) || !std::isfinite(grid.step_m)) throw ParameterError("/step_m", "step_m must be > 0");
  if (!(grid.to_m > grid.from_m)) throw ParameterError("/to_m", "to_m must be greater than from_m");
  if (!((grid.to_m - grid.from_m) / grid.step_m + 1.0 <= 2.0e6)) {
    throw ParameterError("/step_m", "step_m is too small: the grid would have more than 2,000,000 points");
  }
  const double step = model.grid.step_m;
  const double intervals = (model.grid.to_m - model.grid.from_m) / step;
  if (!(std::abs(intervals - std::round(intervals)) <= 1e-6)) {
    throw ParameterError("/step_m", "grid: to_m - from_m must be a whole number of step_m for the spectral model");
  }
}

SpectralWindCost spectral_wind_cost(const SpectralWindModel& model) {
  const double n = std::floor((model.grid.to_m - model.grid.from_m) / model.grid.step_m + 1e-9) + 1.0;
  const double shifts = std::floor(model.max_realization_shift_m / model.grid.step_m + 1e-9);
  const double components = static_cast<double>(model.spectrum.components);
  SpectralWindCost cost;
  cost.sinusoid_updates = components * (n + std::min(shifts, 64.0)) + (shifts > 64.0 ? components * (n + shifts) : 0.0);
  cost.peak_checks = (shifts + 1.0) * n;
  cost.doubles = 4.0 * components + 2.0 * (n + shifts) + 5.0 * n;
  return cost;
}

double spectral_shear_rms_mps(const SpectralWindModel& model, double dh_m) {
  validate(model);
  const DrawnSpectrum d = draw_spectrum(model);
  double structure = 0.0;
  for (std::size_t i = 0; i < d.k.size(); ++i) {
    structure += 2.0 * d.variance[i] * d.scale * (1.0 - std::cos(kTwoPiSpectral * d.k[i] * dh_m));
  }
  return std::sqrt(structure);
}

SpectralWindRealization realize_spectral_wind(const SpectralWindModel& model) {
  validate_spectral_wind_model(model);
  const auto altitudes = model.grid.altitudes_m();
  const double step = model.grid.step_m;
  const double spacing_error = (model.grid.to_m - model.grid.from_m) / step - static_cast<double>(altitudes.size() - 1);
  if (std::abs(spacing_error) > 1e-6) {
    throw ParameterError("/step_m", "grid: to_m - from_m must be a whole number of step_m for the spectral model");
  }
  const std::size_t n = altitudes.size();
  const auto shifts = static_cast<std::size_t>(std::floor(model.max_realization_shift_m / step + 1e-9));
  // The field for the first few shifts, and for all of them only when none of those is accepted
  // (the rotation makes field[j] the same whatever the length computed).
  constexpr std::size_t kFirstShifts = 64;
  std::vector<double> field = random_field(model, n + std::min(shifts, kFirstShifts));

  const auto& jet = model.jet;
  const auto peak_index = static_cast<std::size_t>(std::lround((jet.peak_altitude_m - model.grid.from_m) / step));
  std::vector<double> shape(n);
  for (std::size_t j = 0; j < n; ++j) shape[j] = jet_shape(jet, altitudes[j]);

  for (std::size_t shift = 0; shift <= shifts; ++shift) {
    if (n + shift > field.size()) field = random_field(model, n + shifts);
    // A puts the total at the peak grid point exactly on peak_mps ...
    const double amplitude = (jet.peak_mps - jet.background_mps - field[peak_index + shift]) / shape[peak_index];
    if (!(amplitude > 0.0)) continue;
    // ... and the shift is accepted when every other point stays below it.
    bool single_peak = true;
    for (std::size_t j = 0; j < n && single_peak; ++j) {
      const double total = jet.background_mps + amplitude * shape[j] + field[j + shift];
      single_peak = j == peak_index || total < jet.peak_mps;
    }
    if (!single_peak) continue;

    std::vector<double> perturbation(field.begin() + static_cast<std::ptrdiff_t>(shift),
                                     field.begin() + static_cast<std::ptrdiff_t>(shift + n));
    std::vector<double> mean(n), total(n);
    for (std::size_t j = 0; j < n; ++j) {
      mean[j] = jet.background_mps + amplitude * shape[j];
      total[j] = mean[j] + perturbation[j];
    }
    total[peak_index] = jet.peak_mps;  // exact, not mean + perturbation rounded
    return {WindProfile(altitudes, std::move(total), model.component, std::max(kDefaultMaxGapM, step)),
            std::move(mean), std::move(perturbation), amplitude, static_cast<double>(shift) * step};
  }
  throw ParameterError("/seed", "no realization of seed " + std::to_string(model.seed) +
                              " within max_realization_shift_m peaks at jet.peak_altitude_m; narrow the jet, "
                              "lower spectrum.rms_mps or try another seed");
}

WindProfile spectral_wind_profile(const SpectralWindModel& model) { return realize_spectral_wind(model).profile; }

}  // namespace aeroresp::wind
