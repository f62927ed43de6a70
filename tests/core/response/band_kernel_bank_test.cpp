#include "core/response/band_kernel_bank.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/catalog_fixtures.hpp"

namespace aeroresp::response {
namespace {

// The bank (kernel transforms made once) gives band_wind_response's numbers for any wind with
// the same start altitude, to rounding, and the same window, settle time and convergence flag.
TEST(BandKernelBank, MatchesBandWindResponse) {
  const auto& v = *aeroresp::testing::catalog_vehicle("saturn-c5-like");
  const std::vector<aero::Representation> reps = {aero::Representation::InstantaneousImmersion,
                                                  aero::Representation::PenetrationWithLiftGrowth};
  const std::vector<std::string> coordinates = {"eta1", "xi1", "beta_c"};
  const WindResponseOptions settings;
  for (double t : {50.0, 80.0}) {
    const auto& band = *v.band_at(t);
    const auto wind1 = aeroresp::testing::catalog_wind("profile-1-like");
    const auto kernels = band_impulse_responses(v, band, reps, record_duration_s(band, *wind1) + 1e-9, settings);
    BandKernelBank bank(v, band, reps, coordinates, settings, kernels, wind1->min_altitude_m());
    // Two different winds through the same bank: profile-1-like and a scaled, shifted copy.
    std::vector<double> w = wind1->winds_mps();
    for (std::size_t k = 0; k < w.size(); ++k) w[k] = 0.7 * w[k] + 3.0 * std::sin(0.01 * static_cast<double>(k));
    const wind::WindProfile wind2(wind1->altitudes_m(), w);
    for (const wind::WindProfile* wind : {wind1.get(), &wind2}) {
      const auto a = bank.respond(*wind);
      const auto b = band_wind_response(v, band, *wind, reps, coordinates, settings, &kernels);
      ASSERT_EQ(a.altitude_m, b.altitude_m);
      EXPECT_EQ(a.settle_time_s, b.settle_time_s);
      EXPECT_EQ(a.converged, b.converged);
      EXPECT_EQ(a.window_opens_after_s, b.window_opens_after_s);
      for (const auto& [code, per] : b.responses) {
        for (const auto& [name, series] : per) {
          const auto& mine = a.responses.at(code).at(name);
          ASSERT_EQ(mine.size(), series.size());
          double peak = 0.0, worst = 0.0;
          for (std::size_t k = 0; k < series.size(); ++k) {
            peak = std::max(peak, std::abs(series[k]));
            worst = std::max(worst, std::abs(mine[k] - series[k]));
          }
          EXPECT_LT(worst, 1e-12 * peak) << t << " " << code << " " << name;
        }
      }
    }
    // A wind starting elsewhere is refused (its grid would differ).
    const wind::WindProfile later(std::vector<double>(wind1->altitudes_m().begin() + 4, wind1->altitudes_m().end()),
                                  std::vector<double>(wind1->winds_mps().begin() + 4, wind1->winds_mps().end()));
    EXPECT_THROW(bank.respond(later), std::invalid_argument);
  }
}

}  // namespace
}  // namespace aeroresp::response
