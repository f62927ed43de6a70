#include "core/statistics/ensemble_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/wind/spectral_wind_model.hpp"

namespace aeroresp::statistics {

namespace {

void check_p(double p, const char* what) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument(std::string(what) + " must lie in (0, 1)");
}

// A bootstrap draw's index in [0, n) from a splitmix64 output: its top 53 bits as a uniform in
// [0, 1), times n, truncated (no modulo bias worth noting, n << 2^53). The 53 bits convert
// exactly through a signed integer, which every x86-64 vector unit converts.
inline std::size_t draw_index(std::uint64_t z, std::size_t n) {
  const double u = static_cast<double>(static_cast<std::int64_t>(z >> 11)) * 0x1.0p-53;
  const auto j = static_cast<std::int64_t>(u * static_cast<double>(n));
  const auto last = static_cast<std::int64_t>(n) - 1;
  return static_cast<std::size_t>(j < last ? j : last);
}

constexpr std::size_t kResampleLanes = 8;

// The sums of kResampleLanes resamples of n draws each, lane l drawing from the splitmix64
// state state[l] and adding in draw order. Cloned for AVX-512 where the processor has it: the
// lanes' integer steps, conversions and additions in vector registers (the values loaded one by
// one), the same operations in the same order per lane as the plain clone, so both give the
// same bits.
#if defined(__x86_64__) && defined(__has_attribute)
#if __has_attribute(target_clones)
__attribute__((target_clones("arch=x86-64-v4", "default")))
#endif
#endif
void resample_sums(const double* __restrict values, std::size_t n, const std::uint64_t* __restrict state,
                   double* __restrict sum) {
  std::uint64_t s[kResampleLanes];
  double acc[kResampleLanes];
  for (std::size_t l = 0; l < kResampleLanes; ++l) {
    s[l] = state[l];
    acc[l] = 0.0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t l = 0; l < kResampleLanes; ++l) {
      s[l] += wind::SplitMix64::kGoldenGamma;
      acc[l] += values[draw_index(wind::SplitMix64::mix(s[l]), n)];
    }
  }
  for (std::size_t l = 0; l < kResampleLanes; ++l) sum[l] = acc[l];
}

}  // namespace

double sample_quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile of an empty sample");
  check_p(p, "quantile level");
  const double n = static_cast<double>(sorted.size());
  const double rank = p * (n + 1.0);  // 1-based
  if (rank <= 1.0) return sorted.front();
  if (rank >= n) return sorted.back();
  const auto j = static_cast<std::size_t>(std::floor(rank));
  const double f = rank - static_cast<double>(j);
  return sorted[j - 1] + f * (sorted[j] - sorted[j - 1]);
}

// F(k) = P(B <= k), k = 0..n, for B ~ Binomial(n, p), each term from log-gamma.
static std::vector<double> binomial_cdf_table(std::size_t n, double p) {
  std::vector<double> cdf(n + 1);
  const double lp = std::log(p), lq = std::log1p(-p);
  const double ln_n = std::lgamma(static_cast<double>(n) + 1.0);
  double sum = 0.0;
  for (std::size_t i = 0; i <= n; ++i) {
    const double x = static_cast<double>(i);
    sum += std::exp(ln_n - std::lgamma(x + 1.0) - std::lgamma(static_cast<double>(n - i) + 1.0) + x * lp +
                    (static_cast<double>(n) - x) * lq);
    cdf[i] = std::min(sum, 1.0);
  }
  return cdf;
}

double binomial_cdf(std::size_t k, std::size_t n, double p) {
  check_p(p, "binomial p");
  return k >= n ? 1.0 : binomial_cdf_table(n, p)[k];
}

QuantileInterval quantile_interval(const std::vector<double>& sorted, double p, double confidence) {
  check_p(confidence, "confidence");
  QuantileInterval q;
  q.p = p;
  q.estimate = sample_quantile(sorted, p);
  const std::size_t n = sorted.size();
  const double tail = 0.5 * (1.0 - confidence);
  const std::vector<double> cdf = binomial_cdf_table(n, p);
  // Lower: the largest l with F(l - 1) <= tail (l >= 1).
  std::size_t l = 0;
  for (std::size_t r = 1; r <= n; ++r) {
    if (cdf[r - 1] <= tail) l = r;
  }
  // Upper: the smallest u with 1 - F(u - 1) <= tail (u <= n).
  std::size_t u = 0;
  for (std::size_t r = n; r >= 1; --r) {
    if (1.0 - cdf[r - 1] <= tail) u = r;
  }
  const double below = l > 0 ? cdf[l - 1] : 0.0;
  const double above = u > 0 ? 1.0 - cdf[u - 1] : 0.0;
  q.coverage = 1.0 - below - above;
  if (l > 0) {
    q.lower = sorted[l - 1];
    q.lower_rank = l;
  }
  if (u > 0) {
    q.upper = sorted[u - 1];
    q.upper_rank = u;
  }
  if (l == 0 || u == 0) {
    // The bound needs a rank beyond the sample: P(all n below xi_p) = p^n must be <= tail for an
    // upper bound, (1 - p)^n <= tail for a lower one.
    const double need_upper = std::ceil(std::log(tail) / std::log(p));
    const double need_lower = std::ceil(std::log(tail) / std::log1p(-p));
    q.reason = std::string(u == 0 ? "no upper" : "no lower") + " bound at this confidence with " + std::to_string(n) +
               " values: it takes at least " +
               std::to_string(static_cast<long long>(u == 0 ? need_upper : need_lower)) + " (distribution-free, " +
               "order statistics)";
  }
  return q;
}

SampleSummary summarize_sample(const std::vector<double>& values, double confidence, std::size_t resamples,
                               std::uint64_t seed) {
  if (values.empty()) throw std::invalid_argument("summary of an empty sample");
  check_p(confidence, "confidence");
  if (resamples < 1) throw std::invalid_argument("resamples must be >= 1");
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument("sample values must be finite");
  }
  SampleSummary s;
  s.count = values.size();
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  // Summed in profile order (not sorted order), so the mean is the same however it is reached.
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  s.median = sample_quantile(sorted, 0.5);
  s.p05 = sample_quantile(sorted, 0.05);
  s.p95 = sample_quantile(sorted, 0.95);
  s.min = sorted.front();
  s.max = sorted.back();
  const std::size_t n = values.size();
  std::vector<double> means(resamples);
  // Resample b takes draws b n .. b n + n - 1 of one splitmix64 sequence. Each resample's sum
  // is a chain of dependent additions, so kResampleLanes resamples are drawn side by side, each
  // from its own place in the sequence (SplitMix64::discard) and summed in its own order: the
  // same means, bit for bit, as one resample after another.
  std::size_t b = 0;
  for (; b + kResampleLanes <= resamples; b += kResampleLanes) {
    std::uint64_t state[kResampleLanes];
    double sum[kResampleLanes];
    for (std::size_t l = 0; l < kResampleLanes; ++l) {
      wind::SplitMix64 lane(seed);
      lane.discard(static_cast<std::uint64_t>((b + l) * n));
      state[l] = lane.state();
    }
    resample_sums(values.data(), n, state, sum);
    for (std::size_t l = 0; l < kResampleLanes; ++l) means[b + l] = sum[l] / static_cast<double>(n);
  }
  for (; b < resamples; ++b) {
    wind::SplitMix64 rng(seed);
    rng.discard(static_cast<std::uint64_t>(b * n));
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += values[draw_index(rng.next(), n)];
    means[b] = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  s.ci_lower = resamples > 1 ? sample_quantile(means, 0.5 * (1.0 - confidence)) : means.front();
  s.ci_upper = resamples > 1 ? sample_quantile(means, 0.5 * (1.0 + confidence)) : means.front();
  return s;
}

std::uint64_t statistic_seed(std::uint64_t job_seed, const std::string& name) {
  // FNV-1a of the name, mixed with the job's seed through one splitmix64 step.
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  wind::SplitMix64 mix(job_seed ^ h);
  return mix.next();
}

}  // namespace aeroresp::statistics
