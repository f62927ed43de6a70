#pragma once
// Sinusoidal gust wavelength sweep of one bending mode (N-3C-70-2 §4.2, §5.1, Figs. 11-14):
// per wavelength the largest gust-induced generalized force and the largest response within
// and after nu gust cycles, with resonance (omega_g = omega, eq. 5.1), the critical and optimum
// Strouhal numbers (5.5, 5.6) and the wavelengths of the force's peaks and valleys.

#include <span>
#include <vector>

#include "core/gust/single_mode_gust_model.hpp"

namespace aeroresp::gust {

struct GustSweepOptions {
  double amplitude_mps = 1.0;  // dW_g
  double cycles = 1.0;         // nu
  EntryState entry;            // state of the mode at gust entry (4.48), superposed
  double characteristic_length_m = 0.0;  // L_b* (the report takes L_b* ~ L_b)
  // Response by RK4 time integration (single_mode_time_domain) instead of the closed form: a
  // check an engineer can run; 400 steps per shortest period, maximum over the steps.
  bool time_domain = false;
};

struct GustSweepRow {
  double wavelength_m = 0.0;
  double lb_over_lg = 0.0;        // L_b*/L_g
  double gust_frequency_hz = 0.0; // U/L_g
  Extremum generalized_force;     // max |P(t)|, N
  Extremum response;              // max |q(t)|, the mode's coordinate (m at the gimbal)
  // Within the half-power band of the resonance: |omega_g - omega| <= zeta_T omega.
  bool at_resonance = false;
};

// Samples single_mode_gust_row marches through for one wavelength (24 per shortest period in
// closed form, 400 in the time domain, over the gust and one free period after it): its cost.
double single_mode_row_samples(const SingleModeGustModel& model, double wavelength_m, const GustSweepOptions& settings);

// The most samples one row may take (1e8: about a second): single_mode_gust_row throws
// ParameterError at "/wavelength_m" beyond, a gust so long against the mode's period that it
// is quasi-static (the wavelength is then many thousand body lengths).
inline constexpr double kMaxRowSamples = 1e8;

GustSweepRow single_mode_gust_row(const SingleModeGustModel& model, double wavelength_m,
                                  const GustSweepOptions& settings);
std::vector<GustSweepRow> single_mode_gust_sweep(const SingleModeGustModel& model, std::span<const double> wavelengths_m,
                                                 const GustSweepOptions& settings);

// L_g at which omega_g = 2 pi U / L_g equals omega (5.1).
double resonance_wavelength_m(double omega_rad_s, double velocity_mps);

struct StrouhalNumbers {
  double actual = 0.0;             // S* = (omega/2 pi) L_b* / U, = L_b*/L_g at resonance (5.2)
  std::vector<double> critical;    // (5.5): sigma (odd modes) or sigma + 1/2 (even), sigma = 1..count
  std::vector<double> optimum;     // (5.6): the other set
};
StrouhalNumbers strouhal_numbers(int mode_number, double omega_rad_s, double characteristic_length_m,
                                 double velocity_mps, int count = 3);

// Wavelengths of the interior peaks ("max") and valleys ("min") of the force over a sweep,
// each refined by the parabola through it and its neighbours (in L_b*/L_g, where the peaks
// are evenly spaced); a flat run of rows (where a single-end transient is the largest load)
// counts once, at its middle. Rows must be ordered by wavelength (either way).
struct ExtremeWavelengths {
  std::vector<double> max, min;
};
ExtremeWavelengths extreme_force_wavelengths(const std::vector<GustSweepRow>& rows);

}  // namespace aeroresp::gust
