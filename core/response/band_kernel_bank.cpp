#include "core/response/band_kernel_bank.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/response/duhamel_convolution.hpp"
#include "core/response/output_kernel.hpp"

namespace aeroresp::response {

BandKernelBank::BandKernelBank(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                               const std::vector<aero::Representation>& reps,
                               const std::vector<std::string>& coordinates, const WindResponseSettings& settings,
                               const ImpulseResponses& kernels, double start_altitude_m) {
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

  // As WindConvolution's FFT path: a linear convolution, zero-padded to a fast size.
  size_ = fast_fft_size(2 * n - 1);
  fft_.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  padded_.assign(size_, 0.0);
  const auto model = dynamics::assemble_equations_of_motion(band, vehicle.body);
  const double needed_s = static_cast<double>(n - 1) * dt;
  for (const auto rep : reps) {
    const std::string code(aero::representation_code(rep));
    const auto found = kernels.find(rep);
    if (found == kernels.end() || found->second.trajectory.time_s.back() < needed_s - 1e-9) {
      throw std::invalid_argument("cached impulsive responses missing or shorter than the " + std::to_string(needed_s) +
                                  " s record for " + code);
    }
    for (const auto& name : coordinates) {
      const auto output = output_coordinate(model, band, name, vehicle.stations);
      if (!output) throw std::invalid_argument(*coordinate_problem(model, band, vehicle.stations, name));
      SampledKernel sampled{std::vector<double>(n), {}, 0.0};
      sample_output_kernel(found->second, *output, dt, sampled);
      const double instantaneous = instantaneous_weight(sampled, dt);
      Kernel k{code, name, std::move(sampled.samples), {}, instantaneous, std::move(sampled.rate_samples), {}};
      if (!k.rate_samples.empty()) {
        accelerations_ = true;
        std::fill(padded_.begin(), padded_.end(), 0.0);
        std::copy(k.rate_samples.begin(), k.rate_samples.end(), padded_.begin());
        fft_.fwd(k.rate_spectrum, padded_);
      }
      if (name != "y0") shape_.settle_time_s = std::max(shape_.settle_time_s, settle_time_s(k.samples, dt, settings.settle_fraction));
      std::fill(padded_.begin(), padded_.end(), 0.0);
      std::copy(k.samples.begin(), k.samples.end(), padded_.begin());
      fft_.fwd(k.spectrum, padded_);
      kernels_.push_back(std::move(k));
    }
  }
  shape_.converged = shape_.window_opens_after_s >= shape_.settle_time_s;
  wind_.resize(n);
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
    wind_[k] = wind.at(std::min(grid_.map.altitude_m(static_cast<double>(k) * dt), wind.max_altitude_m()));
  }
  const std::vector<double> weighted = weighted_wind(wind_, dt);
  std::fill(padded_.begin(), padded_.end(), 0.0);
  std::copy(weighted.begin(), weighted.end(), padded_.begin());
  fft_.fwd(wind_spectrum_, padded_);

  std::vector<double> rate;
  if (accelerations_) {  // accelerations by parts, against the wind's rate (output_kernel.hpp)
    rate = wind_rate(wind_, dt);
    const std::vector<double> weighted_rate = weighted_wind(rate, dt);
    std::fill(padded_.begin(), padded_.end(), 0.0);
    std::copy(weighted_rate.begin(), weighted_rate.end(), padded_.begin());
    fft_.fwd(rate_spectrum_, padded_);
  }

  BandWindResponse out = shape_;
  const double end_weight = dt / 3.0 * wind_[0];  // j = 0 carries 1/3, not the pattern's 2/3
  for (const Kernel& kernel : kernels_) {
    spectrum_.resize(kernel.spectrum.size());
    for (std::size_t i = 0; i < spectrum_.size(); ++i) spectrum_[i] = kernel.spectrum[i] * wind_spectrum_[i];
    fft_.inv(product_, spectrum_, static_cast<Eigen::Index>(size_));
    std::vector<double> in_window;
    in_window.reserve(window_samples_.size());
    for (std::size_t k : window_samples_) {
      in_window.push_back(product_[k] - kernel.samples[k] * end_weight + kernel.instantaneous * wind_[k]);
    }
    if (!kernel.rate_samples.empty()) {
      for (std::size_t i = 0; i < spectrum_.size(); ++i) spectrum_[i] = kernel.rate_spectrum[i] * rate_spectrum_[i];
      fft_.inv(product_, spectrum_, static_cast<Eigen::Index>(size_));
      const double start = dt / 3.0 * rate[0], end = kernel.rate_samples.front() * dt / 3.0;
      for (std::size_t j = 0; j < window_samples_.size(); ++j) {
        const std::size_t k = window_samples_[j];
        in_window[j] += product_[k] - kernel.rate_samples[k] * start - end * rate[k] + kernel.rate_samples[k] * wind_[0];
      }
    }
    out.responses[kernel.representation][kernel.coordinate] = std::move(in_window);
  }
  return out;
}

}  // namespace aeroresp::response
