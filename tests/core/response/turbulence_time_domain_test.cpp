// The spectral rms of a band against a long seeded time-domain turbulence
// record run through the existing wind-response route (Duhamel convolution with the impulsive
// responses), agreement within the record's statistical error, computed from the spectrum.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/catalog_fixtures.hpp"
#include "core/response/band_wind_response.hpp"
#include "core/frequency_domain/turbulence_response.hpp"
#include "core/wind/turbulence_record.hpp"

namespace aeroresp::response {
namespace {

TEST(TurbulenceRecord, HasTheSpectrumsVariance) {
  // Ensemble variance of the record = sum Phi dOmega over its wavenumbers; one long sample
  // comes within a few per cent of sigma^2 (its own statistical error).
  const wind::TurbulenceSpectrum s{wind::TurbulenceForm::VonKarman, 2.0, 300.0};
  const auto v = wind::turbulence_record(s, 2.0, 1 << 18, 7);
  double sum = 0.0;
  for (double x : v) sum += x * x;
  EXPECT_NEAR(std::sqrt(sum / v.size()), 2.0, 0.1);
  EXPECT_EQ(wind::turbulence_record(s, 2.0, 1024, 7), wind::turbulence_record(s, 2.0, 1024, 7));
  EXPECT_NE(wind::turbulence_record(s, 2.0, 1024, 7), wind::turbulence_record(s, 2.0, 1024, 8));
  EXPECT_THROW(wind::turbulence_record(s, 2.0, 1023, 7), std::invalid_argument);
}

TEST(TurbulenceTimeDomain, SpectralRmsMatchesALongSeededRecordThroughTheWindRouteSlow) {
  const auto& v = *aeroresp::testing::catalog_vehicle("saturn-c5-like");
  auto band = *v.band_at(70.0);
  const double u = band.velocity_mps;
  const wind::TurbulenceSpectrum spectrum{wind::TurbulenceForm::VonKarman, 2.0, 300.0};
  // The record on the convolution grid of a 12.5 m response increment (8 steps of 1.5625 m), so
  // the route samples it without interpolating: 2^18 points, 410 km, 1020 s at 70 s's U.
  const double dh = 12.5 / 8.0;
  const std::size_t count = 1 << 18;
  const double h0 = 0.0;
  const auto record = wind::turbulence_record(spectrum, dh, count, 18);
  std::vector<double> altitude(count);
  for (std::size_t j = 0; j < count; ++j) altitude[j] = h0 + dh * static_cast<double>(j);
  const wind::WindProfile profile(altitude, record, "W-E", 1e9);
  // The window opens 150 s into the record (the path root's 29 s transient from rest is gone).
  const double from = h0 + 150.0 * u, to = altitude.back();
  band.wind_window = vehicle::WindWindow{0.0, 0.0, from, to, 12.5};
  const std::vector<std::string> names{"phi", "eta1", "eta2", "beta_c"};
  const auto rep = aero::Representation::PenetrationWithLiftGrowth;
  const auto time_domain = band_wind_response(v, band, profile, {rep}, names, WindResponseOptions{});
  const double duration = (to - from) / u;

  // The spectral side over the record's band: its fundamental U / length to 60 Hz (the record's
  // Nyquist frequency is 128 Hz; the responses are negligible that high).
  const double length = dh * static_cast<double>(count);
  const auto f = frequency_grid(u / length, 60.0, 12000, true);
  const auto spectral = band_turbulence_response(v, band, spectrum, {rep}, names, f);
  const auto& spectra = spectral.representations.at(rep);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto& series = time_domain.responses.at("PWLG").at(names[i]);
    double mean = 0.0, sum = 0.0;
    for (double x : series) mean += x;
    mean /= static_cast<double>(series.size());
    for (double x : series) sum += (x - mean) * (x - mean);
    const double measured = std::sqrt(sum / static_cast<double>(series.size()));
    const auto& st = spectra.statistics[i];
    const double variance = st.m0.in_grid + st.m0.above_grid;  // nothing below the fundamental
    const double sigma = std::sqrt(variance);
    // Var(sigma^2 estimate) = (1/T) int_0^inf S^2 df (Gaussian, one-sided S): the record's error.
    double s2 = 0.0;
    for (std::size_t k = 0; k + 1 < f.size(); ++k) {
      s2 += 0.5 * (f[k + 1] - f[k]) * (spectra.psd[i][k] * spectra.psd[i][k] + spectra.psd[i][k + 1] * spectra.psd[i][k + 1]);
    }
    const double error = std::sqrt(s2 / duration) / (2.0 * sigma);
    EXPECT_LT(error, 0.1 * sigma) << names[i];  // the record is long enough to say something
    EXPECT_NEAR(measured, sigma, 3.0 * error) << names[i] << " statistical error " << error / sigma;
    std::printf("%s: spectral rms %.5g, record %.5g, statistical error %.3g %%\n", names[i].c_str(), sigma, measured,
                100.0 * error / sigma);
  }
}

}  // namespace
}  // namespace aeroresp::response
