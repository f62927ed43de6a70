// The calibrated generator model eastern-range-detailed (docs/physics/wind-shear-calibration.md)
// against the published statistic of detailed Cape Kennedy wind profiles: Fichtl (1972, J.
// Spacecraft Rockets 9(2)) found that the mean, the standard deviation and every percentile of the
// wind change over a layer of thickness dh below 1 km grow as dh^0.7. A seeded ensemble generated
// through the wind_ensemble generator must reproduce that growth for the rms and for the 99th
// percentile, and its rms wind change over 1 km must be the stated amplitude.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/wind_ensemble/ensemble_winds.hpp"
#include "api/validation/problem.hpp"
#include "api/inputs/wind_json.hpp"
#include "core/wind/spectral_wind_model.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

constexpr double kShearRmsMps = 3.0;  // an input: no published value is built in
constexpr std::size_t kProfiles = 200;
constexpr std::uint64_t kFirstSeed = 1000;

// The catalog generator model's parameters as the core model (the same fields the wind parser
// reads), with the amplitude and seed given.
wind::SpectralWindModel catalog_model(std::uint64_t seed) {
  const json* doc = catalog_wind_document("eastern-range-detailed");
  EXPECT_NE(doc, nullptr);
  const json& m = doc->at("generator_model");
  wind::SpectralWindModel model;
  model.seed = seed;
  model.grid = {m.at("from_m").get<double>(), m.at("to_m").get<double>(), m.at("step_m").get<double>()};
  model.component = m.at("component").get<std::string>();
  model.jet = {m.at("peak_mps").get<double>(), m.at("peak_altitude_m").get<double>(), m.at("background_mps").get<double>(),
               m.at("width_below_m").get<double>(), m.at("width_above_m").get<double>()};
  model.spectrum.longest_wavelength_m = m.at("longest_wavelength_m").get<double>();
  model.spectrum.shortest_wavelength_m = m.at("shortest_wavelength_m").get<double>();
  model.spectrum.components = m.at("components").get<int>();
  model.spectrum.structure_exponent = m.at("structure_exponent").get<double>();
  model.spectrum.shear_interval_m = m.at("shear_interval_m").get<double>();
  model.spectrum.shear_rms_mps = kShearRmsMps;
  model.max_realization_shift_m = m.at("max_realization_shift_m").get<double>();
  return model;
}

json generator_winds() {
  return {{"generator",
           {{"model", {{"base", "eastern-range-detailed"}, {"shear_rms_mps", kShearRmsMps}}},
            {"count", kProfiles},
            {"seed", kFirstSeed}}}};
}

double slope_of(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / static_cast<double>(x.size()), my += y[i] / static_cast<double>(x.size());
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxy / sxx;
}

double percentile_of(std::vector<double> v, double p) {
  const auto rank = static_cast<std::size_t>(std::floor(p * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank), v.end());
  return v[rank];
}

TEST(WindShearCalibration, GeneratedEnsembleGrowsAsTheIntervalToThePointSevenFichtl1972) {
  const EnsembleWinds winds(generator_winds(), "/winds");
  ASSERT_EQ(winds.count(), kProfiles);
  const std::vector<std::size_t> lags = {4, 8, 12, 16, 24, 32, 40};  // 100 ... 1000 m at 25 m
  std::vector<std::vector<double>> changes(lags.size());              // |du| pooled over profiles
  std::vector<std::vector<double>> mean_square(lags.size());          // per profile
  double theory_ms_1km = 0.0;
  std::vector<double> theory_ms(lags.size(), 0.0);
  for (std::size_t i = 0; i < kProfiles; ++i) {
    // The ensemble's profile is the core realization of the catalog model with seed s + i: the
    // statistics below are of what wind_ensemble runs.
    const auto r = wind::realize_spectral_wind(catalog_model(kFirstSeed + i));
    const auto generated = winds.profile(i);
    ASSERT_EQ(generated->winds_mps(), r.profile.winds_mps()) << "profile " << i;
    // The structure only: the jet's smooth mean is not what the statistic is about.
    const auto& p = r.perturbation_mps;
    for (std::size_t j = 0; j < lags.size(); ++j) {
      double sum = 0.0, n = 0.0;
      for (std::size_t a = 0; a + lags[j] < p.size(); ++a) {
        const double d = p[a + lags[j]] - p[a];
        changes[j].push_back(std::abs(d));
        sum += d * d;
        n += 1.0;
      }
      mean_square[j].push_back(sum / n);
      const double t = wind::spectral_shear_rms_mps(catalog_model(kFirstSeed + i), 25.0 * static_cast<double>(lags[j]));
      theory_ms[j] += t * t / static_cast<double>(kProfiles);
    }
    theory_ms_1km += std::pow(wind::spectral_shear_rms_mps(catalog_model(kFirstSeed + i), 1000.0), 2) / kProfiles;
  }
  // The amplitude: each seed's spectrum is scaled so that its ensemble rms change over 1 km is
  // the input exactly.
  EXPECT_NEAR(std::sqrt(theory_ms_1km), kShearRmsMps, 1e-9);

  std::vector<double> log_dh, log_rms, log_p99, log_theory;
  for (std::size_t j = 0; j < lags.size(); ++j) {
    const double dh = 25.0 * static_cast<double>(lags[j]);
    // The profiles are independent: the standard error of the ensemble mean square is the
    // profiles' scatter over sqrt(n). Four standard errors: a 1-in-16,000 chance of a false alarm.
    double mean = 0.0, var = 0.0;
    for (double v : mean_square[j]) mean += v / static_cast<double>(kProfiles);
    for (double v : mean_square[j]) var += (v - mean) * (v - mean) / static_cast<double>(kProfiles - 1);
    const double standard_error = std::sqrt(var / static_cast<double>(kProfiles));
    EXPECT_NEAR(mean, theory_ms[j], 4.0 * standard_error) << "mean-square wind change over " << dh << " m";
    const double p99 = percentile_of(changes[j], 0.99);
    std::printf("dh %5.0f m: rms %.3f m/s (spectrum %.3f, Fichtl law %.3f), p99 |du| %.3f m/s, p99/rms %.3f\n", dh,
                std::sqrt(mean), std::sqrt(theory_ms[j]), kShearRmsMps * std::pow(dh / 1000.0, 0.7), p99,
                p99 / std::sqrt(mean));
    // Gaussian increments: the 99th percentile of |du| is 2.576 rms (a check of the shape of the
    // distribution, to the 5 % that 200 profiles resolve at the tail).
    EXPECT_NEAR(p99 / std::sqrt(mean), 2.5758, 0.13) << dh;
    log_dh.push_back(std::log(dh));
    log_rms.push_back(0.5 * std::log(mean));
    log_p99.push_back(std::log(p99));
    log_theory.push_back(0.5 * std::log(theory_ms[j]));
  }
  const double slope_rms = slope_of(log_dh, log_rms);
  const double slope_p99 = slope_of(log_dh, log_p99);
  const double slope_theory = slope_of(log_dh, log_theory);
  std::printf("log-log slope 100-1000 m: rms %.3f, p99 %.3f, spectrum %.3f (Fichtl 1972: 0.7)\n", slope_rms,
              slope_p99, slope_theory);
  // Fichtl's 0.7 holds asymptotically (small dh); the spectrum's 30 km outer scale bends the
  // band-limited law to a local slope of 0.63 at 1 km, 0.665 fitted over 100-1000 m
  // (docs/physics/wind-shear-calibration.md): 0.05 is that bias and the sampling together.
  EXPECT_NEAR(slope_theory, 0.7, 0.05);
  EXPECT_NEAR(slope_rms, 0.7, 0.05);
  EXPECT_NEAR(slope_p99, 0.7, 0.05);
  // The 0.7 law itself at every interval, normalised at 1 km: within 12 % down to 100 m.
  for (std::size_t j = 0; j < lags.size(); ++j) {
    const double dh = 25.0 * static_cast<double>(lags[j]);
    const double law = kShearRmsMps * std::pow(dh / 1000.0, 0.7);
    EXPECT_NEAR(std::exp(log_rms[j]) / law, 1.0, 0.12) << dh;
  }
}

TEST(WindShearCalibration, AmplitudeIsARequiredInput) {
  // By name: a generator model is not a profile.
  const Problem by_name = testing::problem_from([] { parse_wind(json("eastern-range-detailed"), "/wind"); });
  EXPECT_EQ(by_name.status, 422);
  EXPECT_EQ(by_name.pointer, "/wind");
  EXPECT_NE(by_name.detail.find("shear_rms_mps"), std::string::npos) << by_name.detail;
  // As a base without the amplitude.
  const Problem no_amplitude = testing::problem_from(
      [] { parse_wind(json{{"model", {{"base", "eastern-range-detailed"}, {"seed", 3}}}}, "/wind"); });
  EXPECT_EQ(no_amplitude.status, 422);
  EXPECT_EQ(no_amplitude.pointer, "/wind/model/shear_rms_mps");
  // As the ensemble generator's model by name.
  const Problem generator = testing::problem_from(
      [] { EnsembleWinds(json{{"generator", {{"model", "eastern-range-detailed"}, {"count", 2}}}}, "/winds"); });
  EXPECT_EQ(generator.status, 422);
  EXPECT_NE(generator.pointer.find("shear_rms_mps"), std::string::npos) << generator.pointer;
  // Varying the other amplitude than the model's.
  const Problem vary = testing::problem_from([] {
    EnsembleWinds(json{{"generator", {{"model", "profile-1-like"}, {"count", 2},
                                      {"vary", {{"shear_rms_mps", {{"distribution", "uniform"}, {"min", 1.0}, {"max", 2.0}}}}}}}},
                  "/winds");
  });
  EXPECT_EQ(vary.pointer, "/winds/generator/vary/shear_rms_mps");
  // Two amplitudes.
  const Problem both = testing::problem_from([] {
    parse_wind(json{{"model", {{"base", "eastern-range-detailed"}, {"seed", 3}, {"shear_rms_mps", 2.0}, {"rms_mps", 2.0}}}},
               "/wind");
  });
  EXPECT_EQ(both.pointer, "/wind/model/rms_mps");
  // Given: a profile, and the amplitude scales the structure (the same seed, twice the shear).
  const auto one = parse_wind(json{{"model", {{"base", "eastern-range-detailed"}, {"seed", 3}, {"shear_rms_mps", 2.0}}}}, "/wind");
  EXPECT_EQ(one.altitudes_m().front(), 2350.0);
  EXPECT_EQ(one.altitudes_m().back(), 19525.0);
  wind::SpectralWindModel m = catalog_model(3);
  m.spectrum.shear_rms_mps = 2.0;
  const double at_2 = wind::spectral_shear_rms_mps(m, 500.0);
  m.spectrum.shear_rms_mps = 4.0;
  EXPECT_NEAR(wind::spectral_shear_rms_mps(m, 500.0), 2.0 * at_2, 1e-12);
}

TEST(WindShearCalibration, ExistingModelsKeepTheirNumbers) {
  // The two-range spectrum scaled by rms_mps is unchanged by the calibrated form's fields (at
  // their defaults): profile-1-like's table is the core model's, bit for bit (the goldens check
  // the results' bytes).
  wind::SpectralWindModel m;
  m.seed = 8116;
  m.grid = {2350.0, 19525.0, 25.0};
  m.jet = {46.3, 13200.0, 5.0, 3500.0, 2500.0};
  m.spectrum = {3.0, 5000.0, 150.0, 60.0, 300};
  const auto catalog = catalog_wind("profile-1-like");
  ASSERT_NE(catalog, nullptr);
  EXPECT_EQ(wind::spectral_wind_profile(m).winds_mps(), catalog->winds_mps());
}

}  // namespace
}  // namespace aeroresp::api
