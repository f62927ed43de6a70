#include "core/response/duhamel_convolution.hpp"

#include <algorithm>
#include <stdexcept>

namespace aeroresp::response {
namespace {

void check_convolution_inputs(std::span<const double> kernel, std::span<const double> wind, double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("Duhamel convolution: dt must be > 0");
  if (wind.empty()) throw std::invalid_argument("Duhamel convolution: empty wind record");
  if (kernel.size() < wind.size()) {
    throw std::invalid_argument("Duhamel convolution: the impulsive response must cover the wind record");
  }
}

}  // namespace

// Simpson weights in tau (times dt): 1/3 at tau = 0, then 4/3 and 2/3 alternating; the end
// weight 1/3 at tau = t multiplies R_i(0) = 0. The interior pattern depends only on the parity
// of j, so the sum is one convolution of R_i with w v plus the end correction at j = 0, whose
// weight is 1/3 rather than the pattern's 2/3.
void weighted_wind_into(std::span<const double> wind, double dt, std::vector<double>& out) {
  out.resize(wind.size());
  for (std::size_t j = 0; j < wind.size(); ++j) out[j] = dt * (j % 2 == 1 ? 4.0 / 3.0 : 2.0 / 3.0) * wind[j];
}

std::vector<double> weighted_wind(std::span<const double> wind, double dt) {
  std::vector<double> w;
  weighted_wind_into(wind, dt, w);
  return w;
}

std::vector<double> duhamel_direct(std::span<const double> kernel, std::span<const double> wind, double dt) {
  check_convolution_inputs(kernel, wind, dt);
  const auto w = weighted_wind(wind, dt);
  std::vector<double> out;
  for (std::size_t k = 0; k < wind.size(); k += 2) {
    double sum = 0.0;
    for (std::size_t j = 0; j <= k; ++j) sum += kernel[k - j] * w[j];
    sum -= kernel[k] * dt / 3.0 * wind[0];  // j = 0 carries 1/3, not the pattern's 2/3
    out.push_back(sum);
  }
  return out;
}

std::vector<double> duhamel_fft(std::span<const double> kernel, std::span<const double> wind, double dt) {
  return WindConvolution(wind, dt, WindConvolution::Method::Fft).apply(kernel);
}

std::size_t fast_fft_size(std::size_t n) {
  std::size_t best = 4;
  while (best < n) best <<= 1;  // a power of two always qualifies
  for (std::size_t p5 = 4; p5 < best; p5 *= 5) {
    for (std::size_t p35 = p5; p35 < best; p35 *= 3) {
      std::size_t m = p35;
      while (m < n) m <<= 1;
      best = std::min(best, m);
    }
  }
  return best;
}

WindConvolution::WindConvolution(std::span<const double> wind, double dt, Method method)
    : wind_(wind.begin(), wind.end()), dt_(dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("Duhamel convolution: dt must be > 0");
  if (wind.empty()) throw std::invalid_argument("Duhamel convolution: empty wind record");
  weighted_ = weighted_wind(wind, dt);
  if (method == Method::Automatic && wind.size() <= kDirectConvolutionLimit) return;
  size_ = fast_fft_size(2 * wind.size() - 1);
  fft_.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  padded_.assign(size_, 0.0);
  std::copy(weighted_.begin(), weighted_.end(), padded_.begin());
  fft_.fwd(wind_spectrum_, padded_);
}

std::vector<double> WindConvolution::apply(std::span<const double> kernel) {
  if (size_ == 0) return duhamel_direct(kernel, wind_, dt_);
  check_convolution_inputs(kernel, wind_, dt_);
  const std::size_t n = wind_.size();
  std::fill(padded_.begin(), padded_.end(), 0.0);
  std::copy(kernel.begin(), kernel.begin() + static_cast<std::ptrdiff_t>(n), padded_.begin());
  fft_.fwd(spectrum_, padded_);
  for (std::size_t i = 0; i < spectrum_.size(); ++i) spectrum_[i] *= wind_spectrum_[i];
  fft_.inv(product_, spectrum_, static_cast<Eigen::Index>(size_));
  std::vector<double> out;
  out.reserve(n / 2 + 1);
  for (std::size_t k = 0; k < n; k += 2) out.push_back(product_[k] - kernel[k] * dt_ / 3.0 * wind_[0]);
  return out;
}

std::vector<double> duhamel(std::span<const double> kernel, std::span<const double> wind, double dt) {
  return WindConvolution(wind, dt).apply(kernel);
}

}  // namespace aeroresp::response
