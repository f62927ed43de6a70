#include "core/statistics/ensemble_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/wind/spectral_wind_model.hpp"

namespace aeroresp::statistics {
namespace {

std::vector<double> ranks(std::size_t n) {
  std::vector<double> x(n);
  std::iota(x.begin(), x.end(), 1.0);
  return x;
}

TEST(EnsembleStatistics, QuantileIsTheOrderStatisticAtRankPTimesNPlusOne) {
  const auto x = ranks(9);  // 1..9
  EXPECT_DOUBLE_EQ(sample_quantile(x, 0.5), 5.0);   // rank 5
  EXPECT_DOUBLE_EQ(sample_quantile(x, 0.25), 2.5);  // rank 2.5
  EXPECT_DOUBLE_EQ(sample_quantile(x, 0.01), 1.0);  // clamped below rank 1
  EXPECT_DOUBLE_EQ(sample_quantile(x, 0.99), 9.0);
  EXPECT_THROW(sample_quantile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(sample_quantile(x, 1.0), std::invalid_argument);
}

TEST(EnsembleStatistics, BinomialCdfMatchesTheDirectSum) {
  // P(B <= 3), B ~ Bin(10, 0.3): sum of C(10, i) 0.3^i 0.7^(10 - i), i = 0..3 = 0.6496107184.
  EXPECT_NEAR(binomial_cdf(3, 10, 0.3), 0.6496107184, 1e-10);
  EXPECT_DOUBLE_EQ(binomial_cdf(10, 10, 0.3), 1.0);
  // Far tails of a large n do not underflow into nonsense: the median of Bin(100000, 0.5).
  EXPECT_NEAR(binomial_cdf(50000, 100000, 0.5), 0.5 + 0.5 * 0.0025231, 1e-5);
}

// Conover §3.2: for n = 100 the 95 % interval of the median is (x_(40), x_(61)), coverage
// 0.9648; for n = 1000 the 99th percentile's is (x_(983), x_(997)), coverage 0.9761 (the ranks
// and coverages from the binomial sums, computed independently).
TEST(EnsembleStatistics, DistributionFreeQuantileIntervalRanks) {
  const auto median = quantile_interval(ranks(100), 0.5, 0.95);
  EXPECT_EQ(median.lower_rank, 40u);
  EXPECT_EQ(median.upper_rank, 61u);
  EXPECT_DOUBLE_EQ(*median.lower, 40.0);
  EXPECT_NEAR(median.coverage, 0.9647998, 1e-6);
  const auto p99 = quantile_interval(ranks(1000), 0.99, 0.95);
  EXPECT_EQ(p99.lower_rank, 983u);
  EXPECT_EQ(p99.upper_rank, 997u);
  EXPECT_NEAR(p99.coverage, 0.9760948, 1e-6);
  EXPECT_GE(p99.coverage, 0.95);
}

TEST(EnsembleStatistics, ExtremePercentileOfASmallSampleHasNoUpperBound) {
  // 99.865 % (3 sigma) from 100 values: P(all 100 below) = 0.99865^100 = 0.87 > 0.025, so no
  // order statistic bounds it from above; it takes ceil(ln 0.025 / ln 0.99865) = 2731 values.
  const auto q = quantile_interval(ranks(100), 0.99865, 0.95);
  EXPECT_FALSE(q.upper.has_value());
  EXPECT_TRUE(q.lower.has_value());
  EXPECT_NE(q.reason.find("2731"), std::string::npos) << q.reason;
}

// The intervals cover the true quantile at least `confidence` of the time: 2000 samples of 50
// uniforms, the true median 0.5.
TEST(EnsembleStatistics, QuantileIntervalCoversAtItsConfidence) {
  wind::SplitMix64 rng(7);
  int covered = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x(50);
    for (double& v : x) v = rng.uniform();
    std::sort(x.begin(), x.end());
    const auto q = quantile_interval(x, 0.5, 0.9);
    if (*q.lower <= 0.5 && 0.5 <= *q.upper) ++covered;
  }
  // Achieved coverage of these ranks for n = 50 is >= 0.9; 2000 trials scatter by ~0.007.
  EXPECT_GE(covered, static_cast<int>(0.88 * trials));
}

TEST(EnsembleStatistics, BootstrapIntervalOfTheMeanIsSeededAndSized) {
  wind::SplitMix64 rng(11);
  std::vector<double> x(400);
  for (double& v : x) v = wind::box_muller(rng).first;  // N(0, 1)
  const auto a = summarize_sample(x, 0.95, 2000, 5);
  const auto b = summarize_sample(x, 0.95, 2000, 5);
  EXPECT_EQ(a.ci_lower, b.ci_lower);  // the same seed, the same interval, bit for bit
  EXPECT_EQ(a.ci_upper, b.ci_upper);
  EXPECT_LT(a.ci_lower, a.mean);
  EXPECT_GT(a.ci_upper, a.mean);
  // Width ~ 2 x 1.96 / sqrt(400) = 0.196 for unit variance.
  EXPECT_NEAR(a.ci_upper - a.ci_lower, 0.196, 0.03);
  const auto c = summarize_sample(x, 0.95, 2000, 6);
  EXPECT_NE(a.ci_lower, c.ci_lower);
  EXPECT_THROW(summarize_sample({1.0, NAN}, 0.95, 10, 1), std::invalid_argument);
}

// The resamples drawn side by side (and, where the processor has it, in vector registers) give
// the interval of the plain definition bit for bit: resample b the draws b n .. b n + n - 1 of
// one splitmix64 sequence, each an index floor(u n), its mean summed in draw order. Resample
// counts that do and do not fill the lanes evenly.
TEST(EnsembleStatistics, BootstrapIntervalIsThatOfOneResampleAfterAnother) {
  wind::SplitMix64 rng(29);
  std::vector<double> x(1000);
  for (double& v : x) v = 1.0 + 0.2 * wind::box_muller(rng).first;
  for (const std::size_t resamples : {1000u, 13u, 1u}) {
    std::vector<double> means;
    wind::SplitMix64 draws(7);
    for (std::size_t b = 0; b < resamples; ++b) {
      double sum = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        const auto j = static_cast<std::size_t>(draws.uniform() * static_cast<double>(x.size()));
        sum += x[std::min(j, x.size() - 1)];
      }
      means.push_back(sum / static_cast<double>(x.size()));
    }
    std::sort(means.begin(), means.end());
    const auto s = summarize_sample(x, 0.9, resamples, 7);
    const double lower = resamples > 1 ? sample_quantile(means, 0.05) : means.front();
    const double upper = resamples > 1 ? sample_quantile(means, 0.95) : means.front();
    EXPECT_EQ(s.ci_lower, lower) << resamples;
    EXPECT_EQ(s.ci_upper, upper) << resamples;
  }
}

TEST(EnsembleStatistics, StatisticSeedsDifferByName) {
  EXPECT_NE(statistic_seed(1, "0/eta1/II/average_ratio"), statistic_seed(1, "0/eta1/II/observed_max_ratio"));
  EXPECT_EQ(statistic_seed(1, "x"), statistic_seed(1, "x"));
  EXPECT_NE(statistic_seed(1, "x"), statistic_seed(2, "x"));
}

}  // namespace
}  // namespace aeroresp::statistics
