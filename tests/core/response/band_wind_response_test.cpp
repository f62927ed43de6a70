#include "core/response/band_wind_response.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/catalog_fixtures.hpp"

namespace aeroresp::response {
namespace {

TEST(BandWindResponse, AUnitStepWindReproducesTheIndicialResponse) {
  // v = 1 m/s from the lowest altitude on: R(t) = R_s(t), CR-326's indicial response.
  const auto& v = *aeroresp::testing::catalog_vehicle("saturn-c5-like");
  const auto& band = *v.band_at(70.0);
  const wind::WindProfile unit({2000.0, 2100.0, 20000.0}, {1.0, 1.0, 1.0}, "W-E", 1e9);
  WindResponseOptions settings;
  const auto r = band_wind_response(v, band, unit, {aero::Representation::PenetrationWithLiftGrowth},
                                    {"phi", "eta1", "beta_c"}, settings);
  const auto model = dynamics::assemble_equations_of_motion(band, v.body);
  const aero::GrowthFunctions growth(v.body, {band.mach, band.velocity_mps, band.dynamic_pressure_pa},
                                     band.cg_station_m, band.mode_shapes());
  auto s = settings.kernel;
  s.duration_s = 40.0;
  const auto step = dynamics::gust_entry_response(model, model.state_space(), growth,
                                                  aero::Representation::PenetrationWithLiftGrowth,
                                                  aero::WindInput::Step, s)
                        .trajectory;
  const auto n = step.states.rows() / 2;
  for (const char* name : {"phi", "eta1", "beta_c"}) {
    const int i = model.index_of(name);
    const auto& series = r.responses.at("PWLG").at(name);
    ASSERT_EQ(series.size(), r.altitude_m.size());
    double peak = step.states.row(i).cwiseAbs().maxCoeff(), worst = 0.0;
    for (std::size_t k = 0; k < series.size(); ++k) {
      const double t = (r.altitude_m[k] - 2000.0) / band.velocity_mps;
      std::size_t j = 0;
      while (j + 1 < step.time_s.size() && step.time_s[j + 1] < t) ++j;
      const double h = step.time_s[j + 1] - step.time_s[j], u = (t - step.time_s[j]) / h;
      const double expected = (1 + 2 * u) * (1 - u) * (1 - u) * step.states(i, j) +
                              u * (1 - u) * (1 - u) * h * step.states(n + i, j) +
                              u * u * (3 - 2 * u) * step.states(i, j + 1) + u * u * (u - 1) * h * step.states(n + i, j + 1);
      worst = std::max(worst, std::abs(series[k] - expected));
    }
    EXPECT_LT(worst, 1e-4 * peak) << name;
  }
  EXPECT_TRUE(r.converged);  // the record starts 6.6 km below the window
  EXPECT_NEAR(r.altitude_m.front(), 8573.0, 12.5);
  EXPECT_NEAR(r.altitude_m.back(), 13940.0, 12.5);
}

TEST(BandWindResponse, FlagsAWindowOpeningBeforeTheResponseHasSettled) {  // Table II footnote a
  const auto& v = *aeroresp::testing::catalog_vehicle("saturn-c5-like");
  const auto& band = *v.band_at(50.0);
  const wind::WindProfile late({3400.0, 7200.0}, {0.0, 10.0}, "W-E", 1e9);
  const auto r = band_wind_response(v, band, late, {aero::Representation::InstantaneousImmersion}, {"eta1"}, {});
  EXPECT_FALSE(r.converged);
  EXPECT_LT(r.window_opens_after_s, r.settle_time_s);
}

TEST(BandWindResponse, RejectsAWindThatMissesTheWindow) {
  const auto& v = *aeroresp::testing::catalog_vehicle("saturn-c5-like");
  const wind::WindProfile low({0.0, 5000.0}, {1.0, 1.0}, "W-E", 1e9);
  EXPECT_THROW(band_wind_response(v, *v.band_at(70.0), low, {aero::Representation::PurePenetration}, {"phi"}, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::response

#include "core/response/direct_wind_response.hpp"

namespace aeroresp::response {
namespace {

TEST(BandWindResponse, DuhamelAndDirectStateSpaceRoutesAgree) {
  // A wind with structure (two sinusoids on a ramp, tabulated every 25 m) through the 70 s band.
  const auto& v = *aeroresp::testing::catalog_vehicle("saturn-c5-like");
  const auto& band = *v.band_at(70.0);
  std::vector<double> h, w;
  for (double a = 2350.0; a <= 14000.0; a += 25.0) {
    h.push_back(a);
    w.push_back(0.002 * (a - 2350.0) + 3.0 * std::sin(a / 400.0) + 1.5 * std::sin(a / 90.0));
  }
  const wind::WindProfile profile(h, w);
  const std::vector<std::string> coords{"phi", "eta1", "eta2", "xi1", "beta_c"};
  for (auto rep : {aero::Representation::InstantaneousImmersion, aero::Representation::PurePenetration,
                   aero::Representation::PenetrationWithLiftGrowth}) {
    WindResponseOptions s;
    const auto duhamel = band_wind_response(v, band, profile, {rep}, coords, s);
    const auto direct = direct_wind_response(v, band, profile, rep, coords, s);
    for (const auto& c : coords) {
      const auto& a = duhamel.responses.at(std::string(aero::representation_code(rep))).at(c);
      const auto& b = direct.at(c);
      ASSERT_EQ(a.size(), b.size());
      double peak = 0.0, worst = 0.0;
      for (std::size_t k = 0; k < a.size(); ++k) {
        peak = std::max(peak, std::abs(b[k]));
        worst = std::max(worst, std::abs(a[k] - b[k]));
      }
      std::printf("%s %s: routes differ by %.2e of peak\n", aero::representation_code(rep).data(), c.c_str(), worst / peak);
      EXPECT_LT(worst, 1e-5 * peak) << aero::representation_code(rep) << " " << c;
    }
  }
}

}  // namespace
}  // namespace aeroresp::response
