#include "core/statistics/spectral_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/parameter_error.hpp"

namespace aeroresp::statistics {
namespace {

std::vector<double> log_grid(double from, double to, std::size_t n) {
  std::vector<double> f(n);
  for (std::size_t k = 0; k < n; ++k) f[k] = from * std::pow(to / from, static_cast<double>(k) / (n - 1));
  return f;
}

TEST(SpectralStatistics, MomentsOfAClosedFormSpectrum) {
  // S = 1/(1 + f^2)^2: m0 = pi/4, m2 = pi/4, so sigma = sqrt(pi)/2 and N0 = 1 Hz.
  const auto f = log_grid(1e-3, 1e3, 4000);
  std::vector<double> s;
  for (double x : f) s.push_back(1.0 / ((1 + x * x) * (1 + x * x)));
  const auto st = spectral_statistics(f, s);
  EXPECT_NEAR(st.rms, std::sqrt(std::numbers::pi) / 2.0, 1e-5);
  EXPECT_NEAR(st.zero_crossing_rate_hz, 1.0, 1e-4);
  EXPECT_NEAR(st.tail_exponent, 4.0, 1e-3);
  EXPECT_FALSE(st.zero_crossing_rate_in_grid_only);
  // The tails: below ~ 1e-3, above ~ 1e-9 / 3 for m0; m2's above ~ 1e3 / 1 (p - 3 = 1).
  EXPECT_NEAR(st.m0.below_grid, 1e-3, 1e-8);
  EXPECT_NEAR(st.m2.above_grid, 1e-3, 1e-5);
  EXPECT_GT(st.m0.quadrature_error, 0.0);
  EXPECT_LT(st.m0.quadrature_error, 1e-5);  // and the sum is that close: rms within 1e-5 above
}

TEST(SpectralStatistics, TailsCarryWhatTheGridMisses) {
  // The same spectrum on a short grid [0.1, 10]: the tail estimates bring the total close.
  const auto f = log_grid(0.1, 10.0, 2000);
  std::vector<double> s;
  for (double x : f) s.push_back(1.0 / ((1 + x * x) * (1 + x * x)));
  const auto st = spectral_statistics(f, s);
  const double exact = std::numbers::pi / 4.0;
  EXPECT_GT(std::abs(st.m0.in_grid - exact), 0.09);        // the grid alone misses ~ 0.1
  EXPECT_NEAR(st.m0.total(), exact, 2e-3);                  // constant below, power law above
}

TEST(SpectralStatistics, ADivergentSecondMomentTailIsStated) {
  // S ~ f^-5/3 at the top (von Karman turbulence itself): m2's tail diverges.
  const auto f = log_grid(0.01, 100.0, 500);
  std::vector<double> s;
  for (double x : f) s.push_back(std::pow(1 + x * x, -5.0 / 6.0));
  const auto st = spectral_statistics(f, s);
  EXPECT_TRUE(std::isinf(st.m2.above_grid));
  EXPECT_TRUE(st.zero_crossing_rate_in_grid_only);
  EXPECT_TRUE(std::isfinite(st.rms));
}

TEST(SpectralStatistics, RicesExceedanceAndTheLevelExceededAreInverse) {
  const double sigma = 2.0, n0 = 0.8, t = 10.0, p = 0.01;
  const double y = level_exceeded(sigma, n0, t, p);
  EXPECT_NEAR(1.0 - std::exp(-exceedance_rate_hz(y, sigma, n0) * t), p, 1e-12);
  EXPECT_DOUBLE_EQ(exceedance_rate_hz(0.0, sigma, n0), n0);
  // Fewer expected zero crossings than the probability asks for: no level above the mean.
  EXPECT_EQ(level_exceeded(sigma, 1e-4, 10.0, 0.5), 0.0);
  EXPECT_THROW(level_exceeded(sigma, n0, t, 1.0), std::invalid_argument);
}

TEST(SpectralStatistics, ExceedanceSettingsNameTheirField) {
  const auto path_of = [](double duration_s, double probability) {
    try {
      validate_exceedance(duration_s, probability);
    } catch (const ParameterError& e) {
      return e.path();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(path_of(10.0, 0.0), "/probability");
  EXPECT_EQ(path_of(10.0, 1.0), "/probability");
  EXPECT_EQ(path_of(0.0, 0.01), "/duration_s");
  EXPECT_EQ(path_of(std::numeric_limits<double>::infinity(), 0.01), "/duration_s");
  EXPECT_EQ(path_of(10.0, 0.01), "accepted");
  // level_exceeded keeps the rule: it throws the same error.
  EXPECT_THROW(level_exceeded(1.0, 1.0, -1.0, 0.01), ParameterError);
}

TEST(SpectralStatistics, RejectsBadGrids) {
  const std::vector<double> f{1.0, 1.0, 2.0}, s{1.0, 1.0, 1.0};
  EXPECT_THROW(spectral_statistics(f, s), std::invalid_argument);
  const std::vector<double> g{1.0, 2.0, 3.0}, bad{1.0, -1.0, 1.0};
  EXPECT_THROW(spectral_statistics(g, bad), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::statistics

namespace aeroresp::statistics {
namespace {

TEST(SpectralStatistics, AKnownTailExponentRunsThroughTheTopOctavesEnvelope) {
  // S = f^-4 with a deep notch at the last point: a fit would be fooled, the known exponent and
  // the envelope are not. Tail = S(f_n) f_n / 3 exactly for the un-notched law.
  const auto f = log_grid(0.1, 10.0, 200);
  std::vector<double> s;
  for (double x : f) s.push_back(std::pow(x, -4.0));
  s.back() *= 1e-6;
  const auto st = spectral_statistics(f, s, 4.0);
  EXPECT_DOUBLE_EQ(st.tail_exponent, 4.0);
  EXPECT_NEAR(st.m0.above_grid, std::pow(10.0, -4.0) * 10.0 / 3.0, 1e-12);
  const auto fitted = spectral_statistics(f, s);
  EXPECT_NE(fitted.tail_exponent, 4.0);
}

}  // namespace
}  // namespace aeroresp::statistics
