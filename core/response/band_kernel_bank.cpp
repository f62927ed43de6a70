#include "core/response/band_kernel_bank.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/response/duhamel_convolution.hpp"
#include "core/response/output_kernel.hpp"

namespace aeroresp::response {
namespace {

// sum (+)= a b over one phase's bins, on split real and imaginary parts: the hot loop of an
// ensemble. Cloned for AVX2 where the processor has it: plain multiplies and adds (no FMA
// contraction in ISO C++ mode), so both clones give the same bits.
#if defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute(target_clones)
__attribute__((target_clones("avx2", "default")))
#endif
#endif
void accumulate_products(const double* __restrict ar, const double* __restrict ai, const double* __restrict br,
                         const double* __restrict bi, double* __restrict sr, double* __restrict si, std::size_t m,
                         bool first) {
  if (first) {
    for (std::size_t i = 0; i < m; ++i) {
      sr[i] = ar[i] * br[i] - ai[i] * bi[i];
      si[i] = ar[i] * bi[i] + ai[i] * br[i];
    }
    return;
  }
  for (std::size_t i = 0; i < m; ++i) {
    sr[i] += ar[i] * br[i] - ai[i] * bi[i];
    si[i] += ar[i] * bi[i] + ai[i] * br[i];
  }
}

}  // namespace

void BandKernelBank::lay_out(const vehicle::VehicleBand& band, const WindResponseOptions& settings,
                             double start_altitude_m) {
  shape_.flight_time_s = band.flight_time_s;
  shape_.window = band_window(band);
  if (start_altitude_m > shape_.window.from_m) {
    std::ostringstream msg;
    msg << "the wind starts at " << start_altitude_m << " m but band " << band.flight_time_s << " s needs "
        << shape_.window.from_m << "-" << shape_.window.to_m << " m";
    throw std::invalid_argument(msg.str());
  }
  grid_ = convolution_grid(band, shape_.window, start_altitude_m, settings.max_step_s);
  const double dt = grid_.step_s;
  const std::size_t n = grid_.samples;
  shape_.step_s = dt;
  window_samples_ = grid_.window_samples();
  for (std::size_t k : window_samples_) shape_.altitude_m.push_back(grid_.map.altitude_m(k * dt));
  shape_.window_opens_after_s = grid_.map.time_s(shape_.window.from_m);

  // The phases of the stride (see the header): kernel phases of ceil(n / s) samples and wind
  // phases of ceil((n - 1) / s) + 1, linearly convolved without wrap-around.
  phases_ = grid_.stride;
  const std::size_t kernel_phase = (n + phases_ - 1) / phases_, wind_phase = (n - 1 + phases_ - 1) / phases_ + 1;
  size_ = fast_fft_size(kernel_phase + wind_phase - 1);
  fft_ = RealFft(size_);
  bins_ = fft_.bins();
  sum_re_.resize(bins_);
  sum_im_.resize(bins_);
  for (std::size_t k : window_samples_) decimated_window_.push_back(k / phases_);
  wind_.resize(n);
  altitudes_.resize(n);
}

void BandKernelBank::settle() {
  for (const PreparedKernel& k : kernels_) {
    double& own = shape_.coordinate_settle_time_s[k.coordinate];
    own = std::max(own, k.settle_time_s);
    // The translation drift never returns; the others settle (CR-326 §III.C).
    if (k.coordinate != "y0") shape_.settle_time_s = std::max(shape_.settle_time_s, k.settle_time_s);
    accelerations_ = accelerations_ || k.has_rate();
  }
  shape_.converged = shape_.window_opens_after_s >= shape_.settle_time_s;
}

BandKernelBank::BandKernelBank(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                               const std::vector<aero::Representation>& reps,
                               const std::vector<std::string>& coordinates, const WindResponseOptions& settings,
                               const ImpulseResponses& kernels, double start_altitude_m) {
  lay_out(band, settings, start_altitude_m);
  const double dt = grid_.step_s;
  const std::size_t n = grid_.samples;
  const auto model = dynamics::assemble_equations_of_motion(band, vehicle.body);
  std::vector<OutputCoordinate> outputs;
  for (const auto& name : coordinates) {
    auto output = output_coordinate(model, band, name, vehicle.stations);
    if (!output) throw std::invalid_argument(*coordinate_problem(model, band, vehicle.stations, name));
    outputs.push_back(std::move(*output));
  }
  const double needed_s = static_cast<double>(n - 1) * dt;
  std::vector<SampledKernel> sampled(coordinates.size(), SampledKernel{std::vector<double>(n), {}, 0.0});
  for (const auto rep : reps) {
    const std::string code(aero::representation_code(rep));
    const auto found = kernels.find(rep);
    if (found == kernels.end() || found->second.trajectory.time_s.back() < needed_s - 1e-9) {
      throw std::invalid_argument("cached impulsive responses missing or shorter than the " + std::to_string(needed_s) +
                                  " s record for " + code);
    }
    sample_output_kernels(found->second, outputs, dt, sampled);
    for (std::size_t c = 0; c < coordinates.size(); ++c) {
      const SampledKernel& kernel = sampled[c];
      PreparedKernel k;
      k.representation = code;
      k.coordinate = coordinates[c];
      k.settle_time_s = settle_time_s(kernel, dt, settings.settle_fraction);
      k.instantaneous = instantaneous_weight(kernel, dt);
      for (std::size_t s : window_samples_) k.at_window.push_back(kernel.samples[s]);
      kernel_spectra(kernel.samples, k.re, k.im);
      if (!kernel.rate_samples.empty()) {
        k.rate_first = kernel.rate_samples.front();
        for (std::size_t s : window_samples_) k.rate_at_window.push_back(kernel.rate_samples[s]);
        kernel_spectra(kernel.rate_samples, k.rate_re, k.rate_im);
      }
      kernels_.push_back(std::move(k));
    }
  }
  settle();
}

BandKernelBank::BandKernelBank(const vehicle::VehicleBand& band, const WindResponseOptions& settings,
                               double start_altitude_m, std::vector<PreparedKernel> prepared) {
  lay_out(band, settings, start_altitude_m);
  const std::size_t spectrum = phases_ * bins_, window = window_samples_.size();
  for (const PreparedKernel& k : prepared) {
    const bool rate_fits = k.rate_re.empty() ? k.rate_im.empty() && k.rate_at_window.empty()
                                             : k.rate_re.size() == spectrum && k.rate_im.size() == spectrum &&
                                                   k.rate_at_window.size() == window;
    if (k.re.size() != spectrum || k.im.size() != spectrum || k.at_window.size() != window || !rate_fits) {
      throw std::invalid_argument("prepared kernel " + k.representation + " " + k.coordinate +
                                  " does not fit the band's convolution grid");
    }
  }
  kernels_ = std::move(prepared);
  settle();
}

BandWindResponse BandKernelBank::respond(const wind::WindProfile& wind) {
  const auto& w = shape_.window;
  if (wind.min_altitude_m() != grid_.map.start_altitude_m || wind.max_altitude_m() < w.to_m) {
    std::ostringstream msg;
    msg << "the wind covers " << wind.min_altitude_m() << "-" << wind.max_altitude_m() << " m but band "
        << shape_.flight_time_s << " s needs " << w.from_m << "-" << w.to_m << " m from "
        << grid_.map.start_altitude_m << " m";
    throw std::invalid_argument(msg.str());
  }
  const double dt = grid_.step_s;
  for (std::size_t k = 0; k < wind_.size(); ++k) {
    altitudes_[k] = std::min(grid_.map.altitude_m(static_cast<double>(k) * dt), wind.max_altitude_m());
  }
  wind.at_each(altitudes_, wind_);
  weighted_wind_into(wind_, dt, weighted_);
  wind_spectra(weighted_, wind_re_, wind_im_);
  std::vector<double> rate;
  if (accelerations_) {  // accelerations by parts, against the wind's rate (output_kernel.hpp)
    rate = wind_rate(wind_, dt);
    weighted_wind_into(rate, dt, weighted_);
    wind_spectra(weighted_, rate_re_, rate_im_);
  }

  BandWindResponse out = shape_;
  const double end_weight = dt / 3.0 * wind_[0];  // j = 0 carries 1/3, not the pattern's 2/3
  for (const PreparedKernel& kernel : kernels_) {
    decimated_sums(kernel.re, kernel.im, wind_re_, wind_im_, sums_);
    std::vector<double> in_window(window_samples_.size());
    for (std::size_t j = 0; j < window_samples_.size(); ++j) {
      const std::size_t k = window_samples_[j];
      in_window[j] = sums_[j] - kernel.at_window[j] * end_weight + kernel.instantaneous * wind_[k];
    }
    if (kernel.has_rate()) {
      decimated_sums(kernel.rate_re, kernel.rate_im, rate_re_, rate_im_, sums_);
      const double start = dt / 3.0 * rate[0], end = kernel.rate_first * dt / 3.0;
      for (std::size_t j = 0; j < window_samples_.size(); ++j) {
        const std::size_t k = window_samples_[j];
        in_window[j] += sums_[j] - kernel.rate_at_window[j] * start - end * rate[k] + kernel.rate_at_window[j] * wind_[0];
      }
    }
    out.responses[kernel.representation][kernel.coordinate] = std::move(in_window);
  }
  return out;
}

void BandKernelBank::kernel_spectra(const std::vector<double>& h, std::vector<double>& re, std::vector<double>& im) {
  re.resize(phases_ * bins_);
  im.resize(phases_ * bins_);
  for (std::size_t r = 0; r < phases_; ++r) {
    double* padded = fft_.sequence();
    std::size_t q = 0;
    for (; q * phases_ + r < grid_.samples; ++q) padded[q] = h[q * phases_ + r];
    std::fill(padded + q, padded + size_, 0.0);
    split_transform(r, re, im);
  }
}

void BandKernelBank::wind_spectra(const std::vector<double>& w, std::vector<double>& re, std::vector<double>& im) {
  re.resize(phases_ * bins_);
  im.resize(phases_ * bins_);
  for (std::size_t r = 0; r < phases_; ++r) {
    double* padded = fft_.sequence();
    // The phase's samples, then zeros to the transform's length (the buffer holds the last
    // inverse transform's output, so everything not written is cleared).
    padded[0] = 0.0;
    std::size_t p = r == 0 ? 0 : 1;
    for (; p * phases_ - r < grid_.samples; ++p) padded[p] = w[p * phases_ - r];
    std::fill(padded + std::max<std::size_t>(p, 1), padded + size_, 0.0);
    split_transform(r, re, im);
  }
}

void BandKernelBank::split_transform(std::size_t r, std::vector<double>& re, std::vector<double>& im) {
  fft_.forward();
  const std::complex<double>* spectrum = fft_.spectrum();
  for (std::size_t i = 0; i < bins_; ++i) {
    re[r * bins_ + i] = spectrum[i].real();
    im[r * bins_ + i] = spectrum[i].imag();
  }
}

void BandKernelBank::decimated_sums(const std::vector<double>& kernel_re, const std::vector<double>& kernel_im,
                                    const std::vector<double>& wind_re, const std::vector<double>& wind_im,
                                    std::vector<double>& out) {
  // Each bin's sum runs over r in order (the first phase assigns): the same additions in both
  // clones.
  for (std::size_t r = 0; r < phases_; ++r) {
    const std::size_t o = r * bins_;
    accumulate_products(kernel_re.data() + o, kernel_im.data() + o, wind_re.data() + o, wind_im.data() + o,
                        sum_re_.data(), sum_im_.data(), bins_, r == 0);
  }
  std::complex<double>* spectrum = fft_.spectrum();
  for (std::size_t i = 0; i < bins_; ++i) spectrum[i] = {sum_re_[i], sum_im_[i]};
  fft_.inverse();  // unnormalized: size_ times the sums
  const double* product = fft_.sequence();
  const double scale = 1.0 / static_cast<double>(size_);
  out.resize(window_samples_.size());
  for (std::size_t j = 0; j < decimated_window_.size(); ++j) out[j] = product[decimated_window_[j]] * scale;
}

}  // namespace aeroresp::response
