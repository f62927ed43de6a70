#include "core/gust/coupled_gust_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/gust/sinusoidal_gust_response.hpp"
#include "core/response/duhamel_convolution.hpp"

namespace aeroresp::gust {
namespace {

// Impulsive response of q'' + 2 zeta w q' + w^2 q = delta(t): e^{-zeta w t} sin(w_d t)/w_d,
// sampled like an integrator's trajectory (non-uniform steps, values and rates).
dynamics::Trajectory oscillator_impulse_response(double w, double zeta, double duration) {
  const double wd = w * std::sqrt(1 - zeta * zeta);
  dynamics::Trajectory tr;
  for (double t = 0.0; t <= duration + 1e-12; t += (t < 1.0 ? 0.002 : 0.004)) tr.time_s.push_back(t);
  tr.states.resize(2, static_cast<Eigen::Index>(tr.time_s.size()));
  for (std::size_t k = 0; k < tr.time_s.size(); ++k) {
    const double t = tr.time_s[k], e = std::exp(-zeta * w * t);
    tr.states(0, static_cast<Eigen::Index>(k)) = e * std::sin(wd * t) / wd;
    tr.states(1, static_cast<Eigen::Index>(k)) = e * (std::cos(wd * t) - zeta * w / wd * std::sin(wd * t));
  }
  return tr;
}

TEST(CoupledGustSweep, RunningConvolutionOfOscillatorKernelIsTheSingleModeClosedForm) {
  // A one-coordinate "coupled model" whose impulsive response is a damped oscillator must give
  // the exact sinusoidal response of that oscillator (one load at zero delay).
  const double w = 2 * std::numbers::pi * 1.3, zeta = 0.03;
  const auto tr = oscillator_impulse_response(w, zeta, 20.0);
  for (double lg : {150.0, 400.0, 1500.0}) {
    const SinusoidalGust gust{4.0, lg, 3, 500.0};
    const CoupledSweepOptions settings{4.0, 0.004};
    ASSERT_LT(coupled_record_s(gust, settings), 20.0);
    const SinusoidalGustResponse exact({w, zeta}, {{0.0, gust.amplitude_mps}}, gust);
    const auto h = coupled_sinusoid_response(tr, 1, 0, gust, settings);
    double worst = 0.0;
    for (std::size_t k = 0; k < h.response.size(); ++k) {
      worst = std::max(worst, std::abs(h.response[k] - exact.displacement(k * h.step_s)));
    }
    const auto m = coupled_sinusoid_maxima(tr, 1, {0}, gust, settings);
    const double peak = exact.max_abs_displacement().value;
    EXPECT_LT(worst, 2e-4 * peak) << lg;
    EXPECT_NEAR(m[0].value, peak, 3e-4 * peak) << lg;
  }
}

TEST(CoupledGustSweep, AgreesWithSimpsonDuhamelOfTheWholeRecord) {
  const double w = 2 * std::numbers::pi * 0.9, zeta = 0.05;
  const auto tr = oscillator_impulse_response(w, zeta, 20.0);
  const SinusoidalGust gust{2.0, 700.0, 2, 500.0};
  const CoupledSweepOptions settings{3.0, 0.002};
  const auto h = coupled_sinusoid_response(tr, 1, 0, gust, settings);
  std::vector<double> kernel(h.response.size()), wind(h.response.size());
  for (std::size_t k = 0; k < kernel.size(); ++k) {
    const double t = k * h.step_s, e = std::exp(-zeta * w * t), wd = w * std::sqrt(1 - zeta * zeta);
    kernel[k] = e * std::sin(wd * t) / wd;
    wind[k] = gust.at(t);
  }
  const auto simpson = response::duhamel(kernel, wind, h.step_s);
  double peak = 0.0, worst = 0.0;
  for (std::size_t j = 0; j < simpson.size(); ++j) {
    peak = std::max(peak, std::abs(simpson[j]));
    worst = std::max(worst, std::abs(simpson[j] - h.response[2 * j]));
  }
  EXPECT_LT(worst, 1e-4 * peak);
}

TEST(CoupledGustSweep, RejectsAKernelShorterThanTheRecord) {
  const auto tr = oscillator_impulse_response(6.0, 0.05, 5.0);
  const SinusoidalGust gust{1.0, 2000.0, 3, 400.0};  // 15 s of gust
  EXPECT_THROW(coupled_sinusoid_maxima(tr, 1, {0}, gust, {}), std::invalid_argument);
  EXPECT_THROW(coupled_sinusoid_maxima(oscillator_impulse_response(6.0, 0.05, 30.0), 1, {1}, gust, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::gust
