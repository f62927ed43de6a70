#pragma once
// The wind-independent half of a band's wind responses, prepared once for many winds (an
// ensemble): the convolution grid, each coordinate's sampled impulsive response,
// its settle time and its spectra. band_wind_response does the same sum for one wind (the two
// agree to rounding, BandKernelBank.MatchesBandWindResponse).
//
// Only the window's samples are reported, every `stride`-th sample of the grid (8 steps per
// 12.5 m for the catalog bands). The Simpson sum y[k] = sum_i h[i] w[k - i] at k = K s (s the
// stride) splits into the stride's phases i = q s + r:
//   y[K s] = sum_r (h_r * w_r)[K],   h_r[q] = h[q s + r],   w_r[p] = w[p s - r]   (w[< 0] = 0),
// so each wind costs s forward FFTs of length about 2 n / s (shared by every kernel) and each
// kernel s spectrum products and one inverse FFT of that length, where the full convolution took
// one inverse FFT of length 2 n per kernel (about 4x the work at s = 8).

#include <complex>
#include <string>
#include <vector>

#include "core/response/band_wind_response.hpp"
#include "core/response/real_fft.hpp"

namespace aeroresp::response {

class BandKernelBank {
 public:
  // Kernels for winds whose table starts at `start_altitude_m` (the record's origin, t = 0) and
  // reaches the band window's top. `kernels` must cover the record (record_duration_s); throws
  // std::invalid_argument as band_wind_response does.
  BandKernelBank(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                 const std::vector<aero::Representation>& reps, const std::vector<std::string>& coordinates,
                 const WindResponseOptions& settings, const ImpulseResponses& kernels, double start_altitude_m);

  // The responses to `wind`, which must start at start_altitude_m and reach the window's top.
  BandWindResponse respond(const wind::WindProfile& wind);

  double start_altitude_m() const { return grid_.map.start_altitude_m; }
  std::size_t transform_size() const { return size_; }

 private:
  // The phases' half spectra, real and imaginary parts apart (phase r's bin i at r * bins + i), so
  // that the products vectorize without shuffles.
  struct Spectra {
    std::vector<double> re, im;
  };
  struct Kernel {
    std::string representation, coordinate;
    std::vector<double> samples;  // for the end corrections
    Spectra spectra;
    double instantaneous = 0.0;  // weight of v(t) itself (output_kernel.hpp)
    // An acceleration's velocity kernel, convolved with the wind's rate (empty otherwise).
    std::vector<double> rate_samples;
    Spectra rate_spectra;
  };
  // The phases' spectra of a kernel (h_r) or of a weighted wind (w_r).
  Spectra kernel_spectra(const std::vector<double>& h);
  Spectra wind_spectra(const std::vector<double>& w);
  // The half spectrum of the transform's sequence into phase r of out.
  void split_transform(std::size_t r, Spectra& out);
  // sum_r a_r b_r, inverted: the decimated Simpson sums at the window's samples (before the
  // end corrections), in window order.
  void decimated_sums(const Spectra& kernel, const Spectra& wind, std::vector<double>& out);

  BandWindResponse shape_;  // everything but the responses
  ConvolutionGrid grid_;
  std::vector<std::size_t> window_samples_;
  std::size_t size_ = 0;    // the phases' FFT length
  std::size_t phases_ = 1;  // the stride
  std::size_t bins_ = 0;    // of a phase's half spectrum
  RealFft fft_;
  std::vector<Kernel> kernels_;
  std::vector<std::size_t> decimated_window_;  // window_samples_ / phases_
  std::vector<double> wind_, altitudes_, sum_re_, sum_im_;
  bool accelerations_ = false;
};

}  // namespace aeroresp::response
