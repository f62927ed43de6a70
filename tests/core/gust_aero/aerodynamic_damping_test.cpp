#include "core/gust_aero/aerodynamic_damping.hpp"
#include "core/gust_aero/aerodynamic_stiffness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/catalog_fixtures.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "tests/core/gust/gust_test_bodies.hpp"

namespace aeroresp::gust {
namespace {

TEST(AerodynamicDamping, AttachedFlowTelescopesToBaseAreaTermOfTheCoupledEquations) {
  // Momentum theory: sum of the section terms -(2/S)[A phi^2] = -(2/S) A_base phi(L)^2, and
  // the generalized damping q S (-D)/U must equal the aerodynamic part of the bending row of
  // CR-326's equations of motion (slender-body B_mm): D(eta,eta) - 2 zeta omega T.
  const auto vehicle = aeroresp::testing::catalog_vehicle("saturn-c5-like");
  const auto& band = *vehicle->band_at(80.0);
  const auto model = dynamics::assemble_equations_of_motion(band, vehicle->body);
  GustAeroConfiguration c;
  c.reference_area_m2 = 20.0;
  c.reference_length_m = 5.0;
  for (std::size_t m = 0; m < band.bending_modes.size(); ++m) {
    const auto& mode = band.bending_modes[m];
    const auto d = damping_coefficients(vehicle->body, mode.shape, c);
    const double base = std::numbers::pi * 5.029 * 5.029, phi_l = mode.shape.value(vehicle->body.length_m());
    EXPECT_NEAR(d.attached, -2.0 / 20.0 * base * phi_l * phi_l, 1e-9 * std::abs(d.attached));
    const int r = model.index_of("eta" + std::to_string(m + 1));
    const double w = 2 * std::numbers::pi * mode.frequency_hz;
    const double aero_eom = model.damping(r, r) - 2.0 * mode.damping_ratio * w * mode.generalized_mass_kg;
    const double aero_here = -band.dynamic_pressure_pa * c.reference_area_m2 * d.total() / band.velocity_mps;
    EXPECT_NEAR(aero_here, aero_eom, 1e-6 * std::abs(aero_eom)) << "mode " << m + 1;
    // And zeta_aero = that over 2 omega T (eq. 4.34).
    const auto zeta = modal_damping(d, {band.velocity_mps, band.dynamic_pressure_pa}, 20.0, w, mode.generalized_mass_kg,
                                    mode.damping_ratio);
    EXPECT_NEAR(zeta.aerodynamic, aero_eom / (2.0 * w * mode.generalized_mass_kg), 1e-9);
    EXPECT_GT(zeta.aerodynamic, 0.0);
  }
}

TEST(AerodynamicStiffness, AttachedFlowIsTheSlenderBodyStiffnessOfTheCoupledEquations) {
  // -q S K must be the aerodynamic part of the bending row's stiffness in CR-326's equations of
  // motion (-Q A_mm): K(eta,eta) - T omega^2 (the catalog engine is massless).
  const auto vehicle = aeroresp::testing::catalog_vehicle("saturn-c5-like");
  const auto& band = *vehicle->band_at(80.0);
  const auto model = dynamics::assemble_equations_of_motion(band, vehicle->body);
  GustAeroConfiguration c;
  c.reference_area_m2 = 20.0;
  c.reference_length_m = 5.0;
  for (std::size_t m = 0; m < band.bending_modes.size(); ++m) {
    const auto& mode = band.bending_modes[m];
    const int r = model.index_of("eta" + std::to_string(m + 1));
    const double w = 2 * std::numbers::pi * mode.frequency_hz;
    const double aero_eom = model.stiffness(r, r) - w * w * mode.generalized_mass_kg;
    const double aero_here = -band.dynamic_pressure_pa * 20.0 * stiffness_coefficients(vehicle->body, mode.shape, c).total();
    EXPECT_NEAR(aero_here, aero_eom, 1e-4 * std::abs(aero_eom)) << "mode " << m + 1;
    // The report's premise (4.33 -> 4.34): small against the structure.
    EXPECT_LT(std::abs(aero_eom) / (w * w * mode.generalized_mass_kg), 0.05) << "mode " << m + 1;
  }
}

TEST(AerodynamicDamping, SeparatedRegionTermsFollowTheQuasiSteadyLag) {
  // eq. (4.20) with q(t - dt) ~ q - dt qdot: a local derivative damps like -C phi(x_bar)^2;
  // a lagged wake-displacement derivative adds -C phi(x_bar) phi(x_N) U dt, U dt growing as
  // the convection slows (4.32).
  const auto body = testing::cone_cylinder();
  const auto mode = testing::uniform_beam_mode(1, 100.0);
  GustAeroConfiguration c;
  c.reference_area_m2 = std::numbers::pi * 25.0;
  c.reference_length_m = 10.0;
  const double attached = damping_coefficients(body, mode, c).attached;
  SeparatedFlowRegion r;
  r.separation_station_m = 20.0;
  r.load_station_m = 30.0;
  r.convection_velocity_ratio = 0.5;
  r.dcn_dalpha_s = 0.3;
  c.separated_regions = {r};
  auto d = damping_coefficients(body, mode, c);
  EXPECT_DOUBLE_EQ(d.attached, attached);
  EXPECT_NEAR(d.separated, -0.3 * mode.value(30.0) * mode.value(30.0), 1e-12);
  c.separated_regions[0].dcn_dalpha_s = 0.0;
  c.separated_regions[0].dcn_dy_per_m = 0.02;
  d = damping_coefficients(body, mode, c);
  EXPECT_NEAR(d.separated, -0.02 * mode.value(30.0) * mode.value(20.0) * 10.0 / 0.5, 1e-12);
}

TEST(AerodynamicDamping, FinsDampAsAnEquivalentSectionAtTheTrailingEdge) {
  GustAeroConfiguration c;
  c.reference_area_m2 = std::numbers::pi * 25.0;
  c.reference_length_m = 10.0;
  c.fins = EquivalentFins{3.0, 95.0};
  const auto mode = testing::uniform_beam_mode(1, 100.0);
  const auto d = damping_coefficients(testing::cone_cylinder(), mode, c);
  EXPECT_NEAR(d.fins, -3.0 * std::pow(mode.value(95.0), 2), 1e-12);
}

}  // namespace
}  // namespace aeroresp::gust
