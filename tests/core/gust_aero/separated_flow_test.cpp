#include "core/gust_aero/separated_flow.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace aeroresp::gust {
namespace {

SeparatedFlowRegion region(double ratio) {
  SeparatedFlowRegion r;
  r.separation_station_m = 2.0;
  r.load_station_m = 12.0;
  r.convection_velocity_ratio = ratio;
  r.dcn_dalpha_n = 0.3;
  r.dcn_dy_per_m = 0.05;
  return r;
}

TEST(SeparatedFlow, KappaOneWhenConvectionAtFreeStreamSpeedGivesTheAttachedFlowDelay) {
  // Eq. (4.8): kappa = 1 for U_bar = U, so the lagged load answers the gust at x_bar/U.
  const auto r = region(1.0);
  EXPECT_DOUBLE_EQ(convective_lag_factor(r), 1.0);
  EXPECT_DOUBLE_EQ(lagged_load_delay_s(r, 400.0), 12.0 / 400.0);
}

TEST(SeparatedFlow, LaggedDelayIsPenetrationToGeneratorPlusConvectionThroughRegion) {
  // kappa x_bar/U = x_N/U + (x_bar - x_N)/U_bar (eq. 4.8 derived from 4.2 and 4.7).
  const auto r = region(0.4);
  const double u = 500.0;
  EXPECT_NEAR(lagged_load_delay_s(r, u), 2.0 / u + 10.0 / (0.4 * u), 1e-15);
  EXPECT_GT(convective_lag_factor(r), 1.0);
  // Slower convection: longer lag.
  EXPECT_GT(lagged_load_delay_s(region(0.3), u), lagged_load_delay_s(r, u));
}

TEST(SeparatedFlow, LaggedDerivativeAddsWakeDisplacementTerm) {
  // Eq. (4.5): Delta'C_N_alpha = (x_bar - x_N) dCN/dy + dCN/dalpha_N.
  EXPECT_DOUBLE_EQ(lagged_normal_force_derivative(region(0.5)), 10.0 * 0.05 + 0.3);
}

TEST(SeparatedFlow, EffectiveAreaIsConvectionRatioSquaredAndMatchesAxialForceDeficit) {
  // (4.29) and (4.28): a flare losing 64 % of its axial force has U_bar/U = 0.6.
  EXPECT_DOUBLE_EQ(effective_area_ratio(region(0.6)), 0.36);
  EXPECT_NEAR(convection_velocity_ratio_from_axial_force(0.36, 1.0), 0.6, 1e-15);
  EXPECT_THROW(convection_velocity_ratio_from_axial_force(1.2, 1.0), std::invalid_argument);
}

TEST(SeparatedFlow, EffectiveAreaRegionSpansSeparationToReattachment) {
  auto r = region(0.5);
  EXPECT_FALSE(in_effective_area_region(r, 5.0));  // no reattachment given: rule off
  r.reattachment_station_m = 20.0;
  EXPECT_TRUE(in_effective_area_region(r, 5.0));
  EXPECT_FALSE(in_effective_area_region(r, 1.0));
  EXPECT_FALSE(in_effective_area_region(r, 21.0));
}

TEST(SeparatedFlow, ValidationNamesTheField) {
  GustAeroConfiguration c{10.0, 2.0, 0.0, {region(0.5)}, std::nullopt, GustPenetration::Penetration};
  EXPECT_NO_THROW(validate(c, 100.0));
  c.separated_regions[0].load_station_m = 1.0;  // ahead of the separation point
  try {
    validate(c, 100.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("separated_flow[0].load_station_m"), std::string::npos);
  }
  c.separated_regions[0] = region(1.5);
  EXPECT_THROW(validate(c, 100.0), std::invalid_argument);
}

}  // namespace
}  // namespace aeroresp::gust
