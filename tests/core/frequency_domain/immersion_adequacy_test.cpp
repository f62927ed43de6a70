#include "core/frequency_domain/immersion_adequacy.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/catalog_fixtures.hpp"

namespace aeroresp::response {
namespace {

using aero::Representation;

BandTurbulenceResponse c5_response(double velocity_factor) {
  const auto& v = *aeroresp::testing::catalog_vehicle("saturn-c5-like");
  auto band = *v.band_at(70.0);
  band.velocity_mps *= velocity_factor;
  const auto f = frequency_grid(0.01, 20.0, 800, true);
  return band_turbulence_response(v, band, {wind::TurbulenceForm::VonKarman, 2.0, 300.0},
                                  {Representation::InstantaneousImmersion, Representation::PenetrationWithLiftGrowth},
                                  {"phi", "eta1", "eta2", "beta_c"}, f);
}

TEST(ImmersionAdequacy, TableAtTheCoupledModesOfTheC5At70s) {
  const auto r = c5_response(1.0);
  const auto table = immersion_adequacy(r, Representation::PenetrationWithLiftGrowth);
  ASSERT_EQ(table.size(), 4u);
  // The coupled modes in the band: rigid body/attitude, two slosh, control, two bending (see
  // docs/catalog/saturn-c5-like.md §11 for the roots).
  ASSERT_GE(r.modes.size(), 5u);
  for (const auto& row : table) {
    ASSERT_EQ(row.modes.size(), r.modes.size());
    // Penetration matters first at high frequency: II and PWLG agree at the lowest frequencies
    // (the same steady state, CR-326 App. III).
    ASSERT_TRUE(row.first_difference_hz.has_value()) << row.coordinate;
    EXPECT_GT(*row.first_difference_hz, 0.05) << row.coordinate;
    for (const auto& m : row.modes) {
      EXPECT_EQ(m.suffices, std::abs(m.magnitude_ratio - 1.0) <= 0.05);
      EXPECT_GE(m.relative_difference, std::abs(m.magnitude_ratio - 1.0) - 1e-12);  // |a - b| >= ||a| - |b||
      EXPECT_GT(m.magnitude_ratio, 0.0);
      EXPECT_LE(std::abs(m.phase_difference_deg), 180.0);
    }
    EXPECT_GT(row.rms_ratio, 0.5);
    EXPECT_LT(row.rms_ratio, 2.0);
  }
}

TEST(ImmersionAdequacy, ImmersionSufficesEverywhereAtAVeryHighBandVelocity) {
  // PWLG -> II as U -> infinity: at 1000 U every mode and rms ratio is within 5 % (at 100 U the
  // penetration phase 2 pi f L/U is still 0.12 rad at the 7 Hz actuator root: 6 % on eta2 there).
  const auto table = immersion_adequacy(c5_response(1000.0), Representation::PenetrationWithLiftGrowth);
  for (const auto& row : table) {
    EXPECT_TRUE(row.suffices) << row.coordinate << " rms ratio " << row.rms_ratio;
    for (const auto& m : row.modes) EXPECT_TRUE(m.suffices) << row.coordinate << " " << m.mode << " " << m.frequency_hz << " " << m.relative_difference;
  }
}

TEST(ImmersionAdequacy, NeedsImmersionAndTheReference) {
  auto r = c5_response(1.0);
  r.representations.erase(Representation::InstantaneousImmersion);
  EXPECT_THROW(immersion_adequacy(r, Representation::PenetrationWithLiftGrowth), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::response
