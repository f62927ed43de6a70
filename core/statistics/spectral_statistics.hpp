#pragma once
// Statistics of a stationary Gaussian response from its one-sided PSD S(f) (f in Hz,
// int_0^inf S df = sigma^2): the rms, Rice's zero-crossing rate and exceedance rate, and the
// level exceeded with a given probability in a given time.
//
//   sigma^2 = m0 = int S df,  m2 = int f^2 S df,
//   N0 = sqrt(m2 / m0)                 upward zero crossings per second (Rice 1944, eq. 3.3-11),
//   N(y) = N0 exp(-y^2 / (2 sigma^2))  upward crossings of the level +y per second,
//   P(at least one crossing of y in T) = 1 - exp(-N(y) T)   (crossings as a Poisson stream),
//   so the level exceeded with probability P in T is y = sigma sqrt(2 ln(N0 T / -ln(1 - P))).
//
// The moments are integrated over the grid by the trapezoidal rule; the parts outside the grid
// are estimated and stated: below the first frequency S is taken as constant (turbulence
// spectra and responses that settle are flat there), above the last as the power law
// S_n (f/f_n)^-p fitted in log-log over the grid's top octave (infinite when p <= 1 for m0,
// p <= 3 for m2). The
// quadrature error is estimated by Richardson's rule from the same sum over every other point.

#include <optional>
#include <span>

namespace aeroresp::statistics {

struct SpectralMoment {
  double in_grid = 0.0;
  double below_grid = 0.0;           // estimate
  double above_grid = 0.0;           // estimate (+inf when the tail's integral diverges)
  double quadrature_error = 0.0;     // |trapezoid(all) - trapezoid(every other)| / 3
  double total() const { return in_grid + below_grid + above_grid; }
};

struct SpectralStatistics {
  SpectralMoment m0, m2;
  double tail_exponent = 0.0;           // p of the high-frequency tail fitted over the top octave
  double rms = 0.0;                     // sqrt(m0.total())
  double zero_crossing_rate_hz = 0.0;   // sqrt(m2/m0) with the tails; over the grid alone when m2's tail diverges
  bool zero_crossing_rate_in_grid_only = false;
};

// Frequencies strictly increasing, > 0, at least 3; psd >= 0 and finite. Throws std::invalid_argument.
// `known_exponent`: the tail's decay when the caller knows it (a response PSD: the input
// spectrum's exponent plus twice the output's relative degree); the tail then runs through the
// envelope of the top octave, S_n = max S_i (f_i / f_n)^p.
SpectralStatistics spectral_statistics(std::span<const double> frequency_hz, std::span<const double> psd,
                                       std::optional<double> known_exponent = std::nullopt);

// Rice's N(y).
double exceedance_rate_hz(double level, double rms, double zero_crossing_rate_hz);
// The exceedance settings' rule: 0 < probability < 1 and duration_s > 0, finite. Throws
// ParameterError at "/probability" or "/duration_s" (a turbulence job's "exceedance").
void validate_exceedance(double duration_s, double probability);
// The level y with P(a crossing of +y within duration_s) = probability; 0 when even the zero
// level is crossed with less than that probability (N0 T <= -ln(1 - P)).
double level_exceeded(double rms, double zero_crossing_rate_hz, double duration_s, double probability);

}  // namespace aeroresp::statistics
