// The vehicle's rules (VehicleBand::validate, Vehicle::validate): each refusal names the field
// by its path in the job document's names, and every catalog vehicle obeys them.

#include "core/vehicle/vehicle.hpp"

#include <string>

#include <gtest/gtest.h>

#include "core/parameter_error.hpp"
#include "tests/support/catalog_fixtures.hpp"

namespace aeroresp {
namespace {

// The path and message a band refuses with, or "" when it is valid.
std::string refusal(const vehicle::VehicleBand& band, double body_length_m) {
  try {
    band.validate(body_length_m);
  } catch (const ParameterError& e) {
    return e.path() + ": " + e.what();
  }
  return "";
}

// The same for a whole vehicle (paths relative to it).
std::string refusal(const vehicle::Vehicle& v) {
  try {
    v.validate();
  } catch (const ParameterError& e) {
    return e.path() + ": " + e.what();
  }
  return "";
}

vehicle::VehicleBand valid_band() {
  vehicle::VehicleBand b;
  b.altitude_m = 8000.0;
  b.mach = 1.0;
  b.velocity_mps = 308.0;
  b.dynamic_pressure_pa = 25000.0;
  b.mass_kg = 2.0e6;
  b.pitch_inertia_kgm2 = 1.0e9;
  b.cg_station_m = 60.0;
  b.gimbal_station_m = 100.0;
  b.bending_modes.resize(1);
  b.bending_modes[0].frequency_hz = 1.2;
  b.bending_modes[0].generalized_mass_kg = 5.0e4;
  b.slosh_modes.push_back({1.0e4, 40.0, 0.8, 0.01});
  return b;
}

TEST(VehicleBandValidate, AValidBandPasses) { EXPECT_EQ(refusal(valid_band(), 100.0), ""); }

TEST(VehicleBandValidate, EachRuleNamesItsField) {
  const double length = 100.0;
  auto with = [](auto change) {
    vehicle::VehicleBand b = valid_band();
    change(b);
    return b;
  };
  EXPECT_EQ(refusal(with([](auto& b) { b.altitude_m = -1.0; }), length), "/altitude_m: 'altitude_m' must be >= 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.mach = 0.0; }), length), "/mach: 'mach' must be > 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.velocity_mps = -3.0; }), length), "/velocity_mps: 'velocity_mps' must be > 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.mass_kg = 0.0; }), length), "/mass_kg: 'mass_kg' must be > 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.pitch_inertia_kgm2 = -1.0; }), length),
            "/pitch_inertia_kgm2: 'pitch_inertia_kgm2' must be > 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.thrust_n = -1.0; }), length), "/thrust_n: 'thrust_n' must be >= 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.cg_station_m = 100.5; }), length),
            "/cg_station_m: the c.g. must lie on the body (0 to L)");
  EXPECT_EQ(refusal(with([](auto& b) { b.gimbal_station_m = -0.1; }), length),
            "/gimbal_station_m: the gimbal must lie on the body (0 to L)");
  EXPECT_EQ(refusal(with([](auto& b) { b.bending_modes[0].frequency_hz = 0.0; }), length),
            "/bending_modes/0/frequency_hz: 'frequency_hz' must be > 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.bending_modes[0].damping_ratio = -0.01; }), length),
            "/bending_modes/0/damping_ratio: 'damping_ratio' must be >= 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.slosh_modes[0].mass_kg = 0.0; }), length),
            "/slosh_modes/0/mass_kg: 'mass_kg' must be > 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.engine.inertia_kgm2 = -1.0; }), length),
            "/engine/inertia_kgm2: 'inertia_kgm2' must be >= 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.engine.compliance_stiffness_nm_per_rad = 0.0; }), length),
            "/engine/compliance_stiffness_nm_per_rad: 'compliance_stiffness_nm_per_rad' must be > 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.rk4_schedule.dt2_s = 0.0; }), length), "/rk4_schedule/dt2_s: 'dt2_s' must be > 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.wind_window = vehicle::WindWindow{0.0, 1.0, 0.0, 1.0, 0.0}; }), length),
            "/wind_window/response_increment_m: 'response_increment_m' must be > 0");
  EXPECT_EQ(refusal(with([](auto& b) { b.control.abar = {1, 0.1, 0.01, 0, 0, 0, 0}; }), length),
            "/control/abar/6: control.abar[6] must be > 0: the control law is sixth order (CR-326 I-7)");
  EXPECT_EQ(refusal(with([](auto& b) { b.engine.compliance_stiffness_nm_per_rad = 1e6; }), length),
            "/engine/inertia_kgm2: engine.inertia_kgm2 must be > 0 when the linkage is compliant (CR-326 I-6)");
  // The ends of the body are on it.
  EXPECT_EQ(refusal(with([](auto& b) { b.cg_station_m = 0.0; b.gimbal_station_m = 100.0; }), length), "");
}

TEST(VehicleBandValidate, TheFlightStateAloneIgnoresTheModes) {
  vehicle::VehicleBand b = valid_band();
  b.bending_modes[0].frequency_hz = -1.0;
  EXPECT_NO_THROW(b.validate_flight_state(100.0));
  EXPECT_THROW(b.validate(100.0), ParameterError);
}

TEST(VehicleValidate, BandsAndStationsArePointedAtByIndex) {
  vehicle::Vehicle v = *testing::catalog_vehicle("saturn-c5-like");
  EXPECT_EQ(refusal(v), "");
  const double length = v.body.length_m();
  v.bands.at(1).mass_kg = -5.0;
  EXPECT_EQ(refusal(v), "/bands/1/mass_kg: 'mass_kg' must be > 0");
  v.bands.at(1).mass_kg = 1.0e6;
  v.stations = {{"fwd_skirt", 10.0}, {"aft", length + 1.0}};
  EXPECT_EQ(refusal(v), "/stations/1/station_m: the station must lie on the body (0 to L)");
  v.stations = {{"a", 10.0}, {"a", 20.0}};
  EXPECT_EQ(refusal(v), "/stations/1/name: two stations are named 'a'");
  v.stations = {{"a b", 10.0}};
  EXPECT_THROW(v.validate(), ParameterError);
  v.stations = {{"", 10.0}};
  EXPECT_THROW(v.validate(), ParameterError);
}

}  // namespace
}  // namespace aeroresp
