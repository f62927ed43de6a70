#include "core/gust_aero/lumped_gust_forces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/catalog_fixtures.hpp"
#include "core/aero/growth_functions.hpp"
#include "core/dynamics/gust_entry_response.hpp"
#include "tests/core/gust/gust_test_bodies.hpp"

namespace aeroresp::gust {
namespace {

double total(const std::vector<LumpedGustForce>& f) {
  double s = 0.0;
  for (const auto& x : f) s += x.coefficient_n;
  return s;
}

TEST(LumpedGustForces, ConeCylinderHasOneAttachedLumpAtTheConeCentroid) {
  const auto body = testing::cone_cylinder();
  const auto mode = testing::uniform_beam_mode(1, 100.0);
  const FlowState flow{500.0, 30000.0};
  GustAeroConfiguration c;
  c.reference_area_m2 = std::numbers::pi * 25.0;
  c.reference_length_m = 10.0;
  const auto f = lumped_gust_forces(body, mode, flow, c);
  ASSERT_EQ(f.size(), 1u);  // the cylinder carries no gust load (D W_g/Dt = 0, eq. 4.12)
  // Centroid of A' = 2 pi R R' on a cone from the apex: int x^2 / int x = 2/3 of its length.
  EXPECT_NEAR(f[0].station_m, 10.0 * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(f[0].delay_s, f[0].station_m / 500.0, 1e-15);
  // (4.26-1): 2 q [A] phi(x_bar).
  EXPECT_NEAR(f[0].coefficient_n, 2.0 * 30000.0 * std::numbers::pi * 25.0 * mode.value(f[0].station_m), 1e-6);
}

TEST(LumpedGustForces, SteadyLoadMatchesTheSlenderBodyGrowthFunctionsAndConvergesWithLumpLength) {
  // A uniform gust (omega_g -> 0): sum_n C_n / U must be the step generalized force Q_m(inf)
  // of the aerodynamic core (CR-326 App. III), per m/s of wind. One lump per C-5 region is the
  // report's approximation; finer lumps converge to the integral.
  const auto vehicle = aeroresp::testing::catalog_vehicle("saturn-c5-like");
  const auto* band = vehicle->band_at(80.0);
  ASSERT_NE(band, nullptr);
  const auto growth = dynamics::band_growth_functions(*vehicle, *band);
  const auto steady = growth.steady_state();
  const FlowState flow{band->velocity_mps, band->dynamic_pressure_pa};
  for (std::size_t m = 0; m < band->bending_modes.size(); ++m) {
    GustAeroConfiguration c;
    c.reference_area_m2 = std::numbers::pi * 5.029 * 5.029;
    c.reference_length_m = 10.058;
    double previous_error = 1e300;
    for (double lump : {0.0, 4.0, 1.0, 0.25}) {
      c.max_lump_length_m = lump;
      const double q = total(lumped_gust_forces(vehicle->body, band->bending_modes[m].shape, flow, c)) / flow.velocity_mps;
      const double error = std::abs(q - steady.modal[m]) / std::abs(steady.modal[m]);
      if (lump == 0.0) {
        EXPECT_LT(error, 0.05) << "mode " << m + 1;
      }
      if (lump == 0.25) {
        EXPECT_LT(error, 1e-3) << "mode " << m + 1;
      }
      EXPECT_LE(error, previous_error * 1.0001) << "mode " << m + 1 << " lump " << lump;
      previous_error = error;
    }
  }
}

TEST(LumpedGustForces, SeparatedRegionAddsLocalAndLaggedLoadsAndScalesItsSectionsByEffectiveArea) {
  const auto body = geometry::BodyOfRevolution({0.0, 10.0, 40.0, 50.0, 100.0}, {0.0, 3.0, 3.0, 5.0, 5.0});
  const auto mode = testing::uniform_beam_mode(1, 100.0);
  const FlowState flow{400.0, 20000.0};
  GustAeroConfiguration c;
  c.reference_area_m2 = std::numbers::pi * 25.0;
  c.reference_length_m = 10.0;
  const auto attached = lumped_gust_forces(body, mode, flow, c);
  ASSERT_EQ(attached.size(), 2u);  // nose cone and flare
  SeparatedFlowRegion r;
  r.separation_station_m = 35.0;  // shock-induced separation ahead of the flare
  r.load_station_m = 45.0;
  r.reattachment_station_m = 50.0;
  r.convection_velocity_ratio = 0.5;
  r.dcn_dalpha_s = 0.4;
  r.dcn_dalpha_n = -0.2;
  r.dcma_dalpha_s = 0.1;
  c.separated_regions.push_back(r);
  const auto f = lumped_gust_forces(body, mode, flow, c);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_DOUBLE_EQ(f[0].coefficient_n, attached[0].coefficient_n);           // nose: attached flow
  EXPECT_NEAR(f[1].coefficient_n, 0.25 * attached[1].coefficient_n, 1e-6);  // flare: (U_bar/U)^2 (4.29)
  const double qs = 20000.0 * c.reference_area_m2;
  EXPECT_EQ(f[2].source, GustForceSource::SeparatedLocal);
  EXPECT_NEAR(f[2].coefficient_n, qs * (0.4 * mode.value(45.0) - 10.0 * 0.1 * mode.slope(45.0)), 1e-6);
  EXPECT_NEAR(f[2].delay_s, 45.0 / 400.0, 1e-15);
  EXPECT_EQ(f[3].source, GustForceSource::SeparatedLagged);
  EXPECT_NEAR(f[3].coefficient_n, qs * (-0.2) * mode.value(45.0), 1e-6);
  EXPECT_NEAR(f[3].delay_s, 35.0 / 400.0 + 10.0 / 200.0, 1e-15);
}

TEST(LumpedGustForces, InstantaneousImmersionHasNoDelays) {
  const auto body = testing::cone_cylinder();
  GustAeroConfiguration c;
  c.reference_area_m2 = std::numbers::pi * 25.0;
  c.reference_length_m = 10.0;
  c.fins = EquivalentFins{2.0, 100.0};
  c.penetration = GustPenetration::InstantaneousImmersion;
  const auto f = lumped_gust_forces(body, testing::uniform_beam_mode(1, 100.0), {500.0, 1.0e4}, c);
  ASSERT_EQ(f.size(), 2u);
  for (const auto& x : f) EXPECT_EQ(x.delay_s, 0.0);
  EXPECT_EQ(f[1].source, GustForceSource::Fins);
  EXPECT_NEAR(f[1].coefficient_n, 1.0e4 * c.reference_area_m2 * 2.0 * 1.0, 1e-6);  // phi(L) = 1
}

}  // namespace
}  // namespace aeroresp::gust
