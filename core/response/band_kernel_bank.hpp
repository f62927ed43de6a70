#pragma once
// The wind-independent half of a band's wind responses, prepared once for many winds (an
// ensemble, issue 16 item 6): the convolution grid, each coordinate's sampled impulsive response,
// its settle time and its spectrum. Each wind then costs one forward FFT of the weighted wind and
// one product and inverse FFT per kernel; band_wind_response does the same sum for one wind
// (the two agree to rounding, BandKernelBank.MatchesBandWindResponse).

#include <complex>
#include <string>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "core/response/band_wind_response.hpp"

namespace aeroresp::response {

class BandKernelBank {
 public:
  // Kernels for winds whose table starts at `start_altitude_m` (the record's origin, t = 0) and
  // reaches the band window's top. `kernels` must cover the record (record_duration_s); throws
  // std::invalid_argument as band_wind_response does.
  BandKernelBank(const vehicle::Vehicle& vehicle, const vehicle::VehicleBand& band,
                 const std::vector<aero::Representation>& reps, const std::vector<std::string>& coordinates,
                 const WindResponseSettings& settings, const ImpulseResponses& kernels, double start_altitude_m);

  // The responses to `wind`, which must start at start_altitude_m and reach the window's top.
  BandWindResponse respond(const wind::WindProfile& wind);

  double start_altitude_m() const { return grid_.map.start_altitude_m; }
  std::size_t transform_size() const { return size_; }

 private:
  struct Kernel {
    std::string representation, coordinate;
    std::vector<double> samples;  // for the j = 0 end correction
    std::vector<std::complex<double>> spectrum;
    double instantaneous = 0.0;  // weight of v(t) itself (output_kernel.hpp)
    // An acceleration's velocity kernel, convolved with the wind's rate (empty otherwise).
    std::vector<double> rate_samples;
    std::vector<std::complex<double>> rate_spectrum;
  };
  BandWindResponse shape_;  // everything but the responses
  ConvolutionGrid grid_;
  std::vector<std::size_t> window_samples_;
  std::size_t size_ = 0;
  Eigen::FFT<double> fft_;
  std::vector<Kernel> kernels_;
  std::vector<double> wind_, padded_, product_;
  std::vector<std::complex<double>> wind_spectrum_, spectrum_, rate_spectrum_;
  bool accelerations_ = false;
};

}  // namespace aeroresp::response
