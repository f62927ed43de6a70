#include "core/statistics/spectral_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/parameter_error.hpp"

namespace aeroresp::statistics {
namespace {

// Trapezoid of g(f) = f^k S(f) over the grid, and over every other point (Richardson's estimate).
SpectralMoment grid_moment(std::span<const double> f, std::span<const double> s, int k) {
  const std::size_t n = f.size();
  const auto g = [&](std::size_t i) { return k == 0 ? s[i] : f[i] * f[i] * s[i]; };  // k = 0 or 2
  double all = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) all += 0.5 * (f[i + 1] - f[i]) * (g(i) + g(i + 1));
  // Every other point, ending on the last (an odd leftover interval is taken at full resolution).
  double half = 0.0;
  std::size_t i = 0;
  for (; i + 2 < n; i += 2) half += 0.5 * (f[i + 2] - f[i]) * (g(i) + g(i + 2));
  for (; i + 1 < n; ++i) half += 0.5 * (f[i + 1] - f[i]) * (g(i) + g(i + 1));
  SpectralMoment m;
  m.in_grid = all;
  m.quadrature_error = std::abs(all - half) / 3.0;
  return m;
}

}  // namespace

SpectralStatistics spectral_statistics(std::span<const double> f, std::span<const double> s,
                                       std::optional<double> known_exponent) {
  if (f.size() != s.size() || f.size() < 3) throw std::invalid_argument("spectral statistics: need >= 3 frequencies, one PSD value each");
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!(f[i] > 0.0) || !std::isfinite(f[i]) || (i > 0 && !(f[i] > f[i - 1]))) {
      throw std::invalid_argument("spectral statistics: frequencies must be finite, > 0 and strictly increasing");
    }
    if (!(s[i] >= 0.0) || !std::isfinite(s[i])) throw std::invalid_argument("spectral statistics: PSD values must be finite and >= 0");
  }
  SpectralStatistics out;
  out.m0 = grid_moment(f, s, 0);
  out.m2 = grid_moment(f, s, 2);
  const double f0 = f.front(), s0 = s.front();
  out.m0.below_grid = s0 * f0;
  out.m2.below_grid = s0 * f0 * f0 * f0 / 3.0;
  // The high-frequency tail: S = S_n (f/f_n)^-p fitted by least squares in log-log over the top
  // octave of the grid (penetration makes the response spectra ripple there, so two points
  // would not do), S_n the fitted value at the last frequency.
  const std::size_t n = f.size();
  const double fn = f[n - 1];
  const double inf = std::numeric_limits<double>::infinity();
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  std::size_t used = 0;
  bool zero = false;
  for (std::size_t i = n; i-- > 0 && (used < 2 || f[i] >= 0.5 * fn);) {
    if (!(s[i] > 0.0)) { zero = true; break; }
    const double x = std::log(f[i] / fn), y = std::log(s[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
    ++used;
  }
  double sn = 0.0;
  if (known_exponent) {
    // The decay is known: the tail through the top octave's envelope, S_n = max S_i (f_i/f_n)^p
    // (so a penetration notch at the last frequency cannot hide it).
    out.tail_exponent = *known_exponent;
    for (std::size_t i = n; i-- > 0 && f[i] >= 0.5 * fn;) sn = std::max(sn, s[i] * std::pow(f[i] / fn, *known_exponent));
  } else if (zero) {
    out.tail_exponent = inf;
  } else {
    const double nn = static_cast<double>(used);
    const double slope = (nn * sxy - sx * sy) / (nn * sxx - sx * sx);
    out.tail_exponent = -slope;
    sn = std::exp((sy - slope * sx) / nn);
  }
  const double p = out.tail_exponent;
  out.m0.above_grid = sn == 0.0 ? 0.0 : (p > 1.0 ? sn * fn / (p - 1.0) : inf);
  out.m2.above_grid = sn == 0.0 ? 0.0 : (p > 3.0 ? sn * fn * fn * fn / (p - 3.0) : inf);
  const double m0 = out.m0.total();
  out.rms = std::sqrt(m0);
  if (std::isfinite(out.m2.above_grid) && std::isfinite(m0)) {
    out.zero_crossing_rate_hz = m0 > 0.0 ? std::sqrt(out.m2.total() / m0) : 0.0;
  } else {
    out.zero_crossing_rate_in_grid_only = true;
    const double g0 = out.m0.in_grid + out.m0.below_grid;
    out.zero_crossing_rate_hz = g0 > 0.0 ? std::sqrt((out.m2.in_grid + out.m2.below_grid) / g0) : 0.0;
  }
  return out;
}

double exceedance_rate_hz(double level, double rms, double n0) {
  if (!(rms > 0.0)) return 0.0;
  return n0 * std::exp(-level * level / (2.0 * rms * rms));
}

void validate_exceedance(double duration_s, double probability) {
  require_parameter(probability > 0.0 && probability < 1.0, "/probability", "probability must be in (0, 1)");
  require_parameter(duration_s > 0.0 && std::isfinite(duration_s), "/duration_s", "duration_s must be a finite number > 0");
}

double level_exceeded(double rms, double n0, double duration_s, double probability) {
  validate_exceedance(duration_s, probability);
  const double needed_rate = -std::log1p(-probability) / duration_s;
  const double ratio = n0 / needed_rate;
  if (!(ratio > 1.0) || !(rms > 0.0)) return 0.0;
  return rms * std::sqrt(2.0 * std::log(ratio));
}

}  // namespace aeroresp::statistics
