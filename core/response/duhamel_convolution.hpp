#pragma once
// Duhamel's integral R(t) = int_0^t R_i(t - tau) v(tau) d tau on a uniform grid (CR-326 §III.D),
// with R_i the impulsive response of one coordinate and v the wind against time.
//
// Quadrature: composite Simpson over tau on the grid, so the result is reported at even
// indices k = 0, 2, 4, ... (Simpson needs an even number of panels). It is fourth-order
// accurate when the kernel is smooth and the wind's kinks (its tabulation points, linear in
// between) fall on even indices: the caller picks the step so that they do. The kernel must
// vanish at 0 (a displacement's impulsive response starts from rest; the impulse moves only
// velocities), which removes the tau = t end term.
//
// Two evaluations of the same sum: direct (O(n^2), for short records) and by FFT (O(n log n));
// they agree to rounding. `duhamel` picks by size; `WindConvolution` does the same for many
// kernels against one wind.

#include <complex>
#include <span>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace aeroresp::response {

// Kernel and wind sampled at 0, dt, 2 dt, ...; the kernel must cover the wind record
// (kernel.size() >= wind.size()). Returns R at t = 0, 2 dt, 4 dt, ..., up to the wind's end.
std::vector<double> duhamel_direct(std::span<const double> kernel, std::span<const double> wind, double dt);
std::vector<double> duhamel_fft(std::span<const double> kernel, std::span<const double> wind, double dt);
std::vector<double> duhamel(std::span<const double> kernel, std::span<const double> wind, double dt);

// The wind times the interior Simpson weights in tau, dt (2/3, 4/3, 2/3, ...): convolved with a
// kernel it gives the sum up to the j = 0 end correction, - kernel[k] dt/3 wind[0].
std::vector<double> weighted_wind(std::span<const double> wind, double dt);
// The same into `out` (resized to the wind's length), for a caller that keeps the buffer.
void weighted_wind_into(std::span<const double> wind, double dt, std::vector<double>& out);

// Below this many samples the direct sum is faster than three FFTs.
inline constexpr std::size_t kDirectConvolutionLimit = 600;

// Duhamel sums of many kernels against one wind record (a band convolves every coordinate of
// every representation with the same wind): the weighted wind, its spectrum and the FFT plan
// (twiddle factors) are made once, so each kernel costs one forward and one inverse real FFT.
// apply(kernel) equals duhamel(kernel, wind, dt) to rounding.
class WindConvolution {
 public:
  enum class Method {
    Automatic,  // the direct sum up to kDirectConvolutionLimit samples, else FFT
    Fft,        // always FFT (duhamel_fft)
  };
  WindConvolution(std::span<const double> wind, double dt, Method method = Method::Automatic);
  std::vector<double> apply(std::span<const double> kernel);
  std::size_t transform_size() const { return size_; }  // 0 when the direct sum is used

 private:
  std::vector<double> wind_, weighted_;
  double dt_;
  std::size_t size_ = 0;
  Eigen::FFT<double> fft_;
  std::vector<std::complex<double>> wind_spectrum_, spectrum_;
  std::vector<double> padded_, product_;
};

// The smallest 4 * 2^a 3^b 5^c >= n: sizes the FFT factors into its fast radices, and a
// multiple of 4 takes its real-input path (a half-length complex transform).
std::size_t fast_fft_size(std::size_t n);

}  // namespace aeroresp::response
