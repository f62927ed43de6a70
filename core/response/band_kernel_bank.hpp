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
#include "core/numerics/real_fft.hpp"

namespace aeroresp::response {

// One coordinate's kernel of one representation as the bank holds it: exactly what respond()
// needs of it (what the impulse-response cache keeps of a band, so that a cached band costs one
// profile of an ensemble), for the grid of a band, settings and start altitude.
struct PreparedKernel {
  std::string representation, coordinate;
  double settle_time_s = 0.0;  // of this kernel (settle_fraction of its peak)
  double instantaneous = 0.0;  // weight of v(t) itself (output_kernel.hpp)
  std::vector<double> at_window;  // h at the window's samples, for the j = 0 end correction
  // The phases' half spectra, real and imaginary parts apart (phase r's bin i at r * bins + i),
  // so that the products vectorize without shuffles.
  std::vector<double> re, im;
  // An acceleration's velocity kernel h_v, convolved with the wind's rate (all empty otherwise).
  double rate_first = 0.0;  // h_v(0)
  std::vector<double> rate_at_window, rate_re, rate_im;
  bool has_rate() const { return !rate_re.empty(); }
};

class BandKernelBank {
 public:
  // Kernels for winds whose table starts at `start_altitude_m` (the record's origin, t = 0) and
  // reaches the band window's top. `kernels` must cover the record (record_duration_s); throws
  // std::invalid_argument as band_wind_response does.
  BandKernelBank(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                 const std::vector<aero::Representation>& reps, const std::vector<std::string>& coordinates,
                 const WindResponseOptions& settings, const ImpulseResponses& kernels, double start_altitude_m);
  // The same bank from kernels prepared before (prepared() of a bank of the same band, settings
  // and start altitude). Throws std::invalid_argument when their sizes do not fit that grid.
  BandKernelBank(const vehicle::VehicleBand& band, const WindResponseOptions& settings, double start_altitude_m,
                 std::vector<PreparedKernel> prepared);

  // The responses to `wind`, which must start at start_altitude_m and reach the window's top.
  BandWindResponse respond(const wind::WindProfile& wind);

  double start_altitude_m() const { return grid_.map.start_altitude_m; }
  std::size_t transform_size() const { return size_; }
  const std::vector<PreparedKernel>& prepared() const { return kernels_; }

 private:
  // The grid, the window and the transform of the band for winds from start_altitude_m.
  void lay_out(const vehicle::VehicleBand& band, const WindResponseOptions& settings, double start_altitude_m);
  // Takes the kernels' settle times into the shape (after kernels_ is filled).
  void settle();
  // The phases' spectra of a kernel (h_r) or of a weighted wind (w_r), into re and im.
  void kernel_spectra(const std::vector<double>& h, std::vector<double>& re, std::vector<double>& im);
  void wind_spectra(const std::vector<double>& w, std::vector<double>& re, std::vector<double>& im);
  // The half spectrum of the transform's sequence into phase r of re and im.
  void split_transform(std::size_t r, std::vector<double>& re, std::vector<double>& im);
  // sum_r a_r b_r, inverted: the decimated Simpson sums at the window's samples (before the
  // end corrections), in window order.
  void decimated_sums(const std::vector<double>& kernel_re, const std::vector<double>& kernel_im,
                      const std::vector<double>& wind_re, const std::vector<double>& wind_im, std::vector<double>& out);

  BandWindResponse shape_;  // everything but the responses
  ConvolutionGrid grid_;
  std::vector<std::size_t> window_samples_;
  std::size_t size_ = 0;    // the phases' FFT length
  std::size_t phases_ = 1;  // the stride
  std::size_t bins_ = 0;    // of a phase's half spectrum
  RealFft fft_;
  std::vector<PreparedKernel> kernels_;
  std::vector<std::size_t> decimated_window_;  // window_samples_ / phases_
  std::vector<double> wind_, altitudes_, sum_re_, sum_im_;
  std::vector<double> wind_re_, wind_im_, rate_re_, rate_im_, sums_, weighted_;  // respond()'s scratch
  bool accelerations_ = false;
};

}  // namespace aeroresp::response
