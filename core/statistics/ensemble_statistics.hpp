#pragma once
// Statistics across an ensemble of wind profiles (CR-326 §VI recommendation
// 3): percentiles of the maxima with distribution-free confidence bounds from order statistics,
// and the distribution of a ratio with a seeded bootstrap confidence interval of its mean.
// docs/physics/ensembles.md states the definitions and their sources.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aeroresp::statistics {

// The sample p-quantile (0 < p < 1) of sorted values x_(1) <= ... <= x_(n): the order statistic
// at rank p (n + 1), linear between neighbours and clamped to [x_(1), x_(n)] (Hyndman & Fan
// 1996, definition 6: the plotting position m/(n+1) of CR-326's Gumbel analysis). Throws on
// an empty sample or p outside (0, 1).
double sample_quantile(const std::vector<double>& sorted, double p);

// A distribution-free confidence interval of the population p-quantile: the order statistics
// x_(l) <= x_(u) with P(x_(l) > xi_p) = P(B <= l - 1) <= (1 - confidence)/2 and
// P(x_(u) < xi_p) = P(B >= u) <= (1 - confidence)/2, B ~ Binomial(n, p), l the largest and u
// the smallest such ranks (Conover, Practical Nonparametric Statistics, 3rd ed., §3.2; Hahn &
// Meeker, Statistical Intervals, §5.2). A bound that needs a rank outside 1..n does not exist
// for this n: it is absent and `reason` says how many values it would take.
struct QuantileInterval {
  double p = 0.0;
  double estimate = 0.0;
  std::optional<double> lower, upper;
  std::size_t lower_rank = 0, upper_rank = 0;  // 1-based; 0 when absent
  double coverage = 0.0;  // P(x_(l) <= xi_p <= x_(u)) achieved (a missing bound counts as +-inf)
  std::string reason;
};
QuantileInterval quantile_interval(const std::vector<double>& sorted, double p, double confidence);

// P(B <= k) for B ~ Binomial(n, p), summed in log space (no underflow for n in the millions).
double binomial_cdf(std::size_t k, std::size_t n, double p);

// Distribution of a sample (e.g. one ratio over the profiles), finite values only.
struct SampleSummary {
  std::size_t count = 0;
  double mean = 0.0, median = 0.0, p05 = 0.0, p95 = 0.0, min = 0.0, max = 0.0;
  // Percentile bootstrap interval of the mean (Efron & Tibshirani, An Introduction to the
  // Bootstrap, 1993, §13.3): `resamples` resamples of size n drawn with replacement by
  // splitmix64 from `seed`, the (1 - confidence)/2 and (1 + confidence)/2 sample quantiles of
  // their means. Deterministic from the values (in order) and the seed.
  double ci_lower = 0.0, ci_upper = 0.0;
};
// Throws std::invalid_argument for an empty sample, a non-finite value, confidence outside
// (0, 1) or resamples < 1.
SampleSummary summarize_sample(const std::vector<double>& values, double confidence, std::size_t resamples,
                               std::uint64_t seed);

// A seed for one statistic of a job from the job's bootstrap seed and the statistic's name, so
// each statistic's resampling is independent of which others are computed and in what order.
std::uint64_t statistic_seed(std::uint64_t job_seed, const std::string& name);

}  // namespace aeroresp::statistics
