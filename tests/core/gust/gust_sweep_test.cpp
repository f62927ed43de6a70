#include "core/gust/gust_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "tests/core/gust/gust_test_bodies.hpp"

namespace aeroresp::gust {
namespace {

// Fig. 13's simple geometry: a cone-cylinder with fins at the base, the fins made as strong as
// the nose so both ends load alike; a uniform free-free beam mode.
constexpr double kLoadSpacing = 100.0 - 20.0 / 3.0;  // nose-cone centroid to fins: L_b* of eq. 5.3
constexpr double kVelocity = 400.0;

SingleModeGustModel cone_cylinder_model(int mode_number, double structural_zeta = 0.005, double frequency_hz = 0.0) {
  const auto body = testing::cone_cylinder();
  vehicle::BendingMode mode;
  mode.frequency_hz = frequency_hz > 0.0 ? frequency_hz : (mode_number == 1 ? 2.0 : 5.5);
  mode.damping_ratio = structural_zeta;
  mode.generalized_mass_kg = 2.0e5;
  mode.shape = testing::uniform_beam_mode(mode_number, 100.0);
  GustAeroConfiguration c;
  c.reference_area_m2 = std::numbers::pi * 25.0;
  c.reference_length_m = 10.0;
  const double nose = std::abs(mode.shape.value(20.0 / 3.0));
  c.fins = EquivalentFins{2.0 * nose, 100.0};  // C_N_alpha phi(L) = 2 (A/S) phi(x_nose)
  return single_mode_gust_model(body, mode, mode_number, {kVelocity, 2.0e4}, c);
}

std::vector<double> wavelengths_for(double lb, double from_ratio, double to_ratio, int count) {
  std::vector<double> l;
  for (int i = 0; i < count; ++i) l.push_back(lb / (from_ratio + (to_ratio - from_ratio) * i / (count - 1)));
  return l;
}

void expect_force_peaks_at(int mode_number, double offset) {
  const auto model = cone_cylinder_model(mode_number);
  const double lb_star = kLoadSpacing;
  GustSweepOptions s;
  s.cycles = 4;
  s.characteristic_length_m = lb_star;
  const auto rows = single_mode_gust_sweep(model, wavelengths_for(lb_star, 0.7, 3.8, 311), s);
  const auto ext = extreme_force_wavelengths(rows);
  ASSERT_GE(ext.max.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const double ratio = lb_star / ext.max[k];
    const double sigma = std::round(ratio - offset);
    EXPECT_NEAR(ratio, sigma + offset, 0.02) << "mode " << mode_number << " peak " << k;
    // L_b* ~ L_b (the report): the peaks are near sigma in L_b/L_g too.
    EXPECT_NEAR(100.0 / ext.max[k], sigma + offset, 0.1 * (sigma + offset));
  }
  // (5.4): least at the other set (during full immersion the two ends cancel; the larger of the
  // single-end transients is what remains).
  for (double sigma : {1.0, 2.0, 3.0}) {
    const double peak = single_mode_gust_row(model, lb_star / (sigma + offset), s).generalized_force.value;
    const double valley = single_mode_gust_row(model, lb_star / (sigma + 0.5 - offset), s).generalized_force.value;
    EXPECT_LT(valley, 0.6 * peak) << "mode " << mode_number << " sigma " << sigma;
  }
}

TEST(GustSweep, OddModeForcePeaksWhereBodyLengthIsWholeWavelengths_Eq5_3) { expect_force_peaks_at(1, 0.0); }
TEST(GustSweep, EvenModeForcePeaksAtHalfWavelengthsMore_Eq5_3) { expect_force_peaks_at(2, 0.5); }

// A first mode whose resonance falls at a force peak: critical Strouhal number S* = 1 (5.5).
double critical_frequency_hz(double strouhal) { return strouhal * kVelocity / kLoadSpacing; }

TEST(GustSweep, ResponsePeaksAtResonanceWhereGustFrequencyIsModeFrequency_Eq5_1) {
  const auto model = cone_cylinder_model(1, 0.005, critical_frequency_hz(1.0));
  const double l_res = resonance_wavelength_m(model.omega_rad_s, kVelocity);
  EXPECT_NEAR(l_res, kLoadSpacing, 1e-9);
  GustSweepOptions s;
  s.cycles = 30;
  s.characteristic_length_m = kLoadSpacing;
  std::vector<double> l;
  for (int i = 0; i <= 400; ++i) l.push_back(l_res * (0.8 + 0.4 * i / 400.0));
  const auto rows = single_mode_gust_sweep(model, l, s);
  std::size_t best = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].response.value > rows[best].response.value) best = i;
  }
  EXPECT_NEAR(rows[best].wavelength_m / l_res, 1.0, 0.01);
  EXPECT_TRUE(rows[best].at_resonance);
  EXPECT_FALSE(rows.front().at_resonance);
  // Off resonance an order of magnitude less (Fig. 11b).
  EXPECT_GT(rows[best].response.value, 10.0 * rows.front().response.value);
  EXPECT_GT(rows[best].response.value, 10.0 * rows.back().response.value);
}

TEST(GustSweep, ResonanceAtCriticalStrouhalNumberLoadsMoreThanAtOptimum_Eq5_5_5_6) {
  // Same vehicle, stiffness tuned so resonance meets a force peak (S* = 1) or a valley (S* = 1.5):
  // the resonant response per unit of dynamic amplification, q omega^2 zeta_T, follows the force.
  GustSweepOptions s;
  s.cycles = 30;
  s.characteristic_length_m = kLoadSpacing;
  auto resonant_load = [&](double strouhal) {
    const auto m = cone_cylinder_model(1, 0.005, critical_frequency_hz(strouhal));
    const auto row = single_mode_gust_row(m, resonance_wavelength_m(m.omega_rad_s, kVelocity), s);
    EXPECT_NEAR(row.lb_over_lg, strouhal_numbers(1, m.omega_rad_s, kLoadSpacing, kVelocity).actual, 1e-9);
    return row.response.value * m.omega_rad_s * m.omega_rad_s * m.damping.total();
  };
  EXPECT_GT(resonant_load(1.0), 3.0 * resonant_load(1.5));
  EXPECT_GT(resonant_load(2.0), 3.0 * resonant_load(2.5));
}

TEST(GustSweep, StructuralDampingMattersAtResonanceAndHardlyOffIt) {
  // §5.1: "the same is true about the effect of structural damping on the off-resonance
  // response. At resonance, the effect of damping is of course dominant (4.51)."
  const double f = critical_frequency_hz(1.0);
  const auto light = cone_cylinder_model(1, 0.005, f), heavy = cone_cylinder_model(1, 0.02, f);
  GustSweepOptions s;
  s.cycles = 400;  // long enough for both to reach their steady amplitude, ~ 1/zeta_T (4.51)
  s.characteristic_length_m = kLoadSpacing;
  const double l_res = resonance_wavelength_m(light.omega_rad_s, kVelocity);
  const double at_light = single_mode_gust_row(light, l_res, s).response.value;
  const double at_heavy = single_mode_gust_row(heavy, l_res, s).response.value;
  const double ratio_zeta = heavy.damping.total() / light.damping.total();
  EXPECT_NEAR(at_light / at_heavy, ratio_zeta, 0.05 * ratio_zeta);
  const double off_light = single_mode_gust_row(light, 2.0 * l_res, s).response.value;
  const double off_heavy = single_mode_gust_row(heavy, 2.0 * l_res, s).response.value;
  EXPECT_LT(std::abs(off_light / off_heavy - 1.0), 0.05);
}

TEST(GustSweep, StrouhalNumbersOfEqs5_5And5_6) {
  const auto odd = strouhal_numbers(1, 2 * std::numbers::pi * 2.0, 100.0, 400.0);
  EXPECT_DOUBLE_EQ(odd.actual, 0.5);
  EXPECT_EQ(odd.critical, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(odd.optimum, (std::vector<double>{1.5, 2.5, 3.5}));
  const auto even = strouhal_numbers(2, 2 * std::numbers::pi * 2.0, 100.0, 400.0);
  EXPECT_EQ(even.critical, (std::vector<double>{1.5, 2.5, 3.5}));
  // At resonance L_b*/L_g is the actual Strouhal number (5.2).
  EXPECT_NEAR(100.0 / resonance_wavelength_m(2 * std::numbers::pi * 2.0, 400.0), odd.actual, 1e-12);
}

TEST(GustSweep, MaximumForceIsTheLargestOfADenseSampling) {
  const auto model = cone_cylinder_model(1);
  const SinusoidalGust g{3.0, 137.0, 3, 400.0};
  const auto m = max_abs_generalized_force(model.forces, g);
  double sampled = 0.0;
  for (double t = 0.0; t < 2.0; t += 1e-5) {
    sampled = std::max(sampled, std::abs(generalized_gust_force(model.forces, 400.0, [&](double s) { return g.at(s); }, t)));
  }
  EXPECT_NEAR(m.value, sampled, 1e-6 * sampled);
  EXPECT_GE(m.value, sampled * (1 - 1e-12));
}

TEST(GustSweep, OffResonanceMaximumIsReachedWithinTwoGustCycles_Fig10b) {
  // §5.1: the transient gives the maximum amplitude off resonance (omega_g/omega = 0.6 in
  // Fig. 10b) and "only two consecutive sinusoidal gust waves are needed to reach" it.
  const auto model = cone_cylinder_model(1, 0.005, critical_frequency_hz(1.0));
  const double l = resonance_wavelength_m(model.omega_rad_s, kVelocity) / 0.6;
  GustSweepOptions s;
  s.characteristic_length_m = kLoadSpacing;
  s.cycles = 12;
  const auto row = single_mode_gust_row(model, l, s);
  const double twelve = row.response.value;
  EXPECT_LT(row.response.time_s, 2.0 * l / kVelocity + 100.0 / kVelocity);
  // and the steady amplitude is approached from above: the forced amplitude alone is smaller.
  const double w = model.omega_rad_s, wg = 0.6 * w, zeta = model.damping.total();
  std::complex<double> sum = 0.0;
  for (const auto& f : model.forces) sum += f.coefficient_n * std::polar(1.0, -wg * f.delay_s);
  const double forced = std::abs(sum) * s.amplitude_mps / kVelocity / model.generalized_mass_kg /
                        std::abs(std::complex<double>(w * w - wg * wg, 2 * zeta * w * wg));
  EXPECT_GT(twelve, 1.2 * forced);
}

}  // namespace
}  // namespace aeroresp::gust
