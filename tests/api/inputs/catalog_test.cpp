// The built-in catalog vehicle `saturn-c5-like` against CR-326 (Tables I and II, §III.B timing),
// the US Standard Atmosphere 1976 and basic physical plausibility; and inline vehicles: the
// catalog document given inline runs like the catalog name, and a bad field is a 422 problem
// whose JSON pointer names the field.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/cached_kernels.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "tests/api/problem_testing.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "core/aero/growth_functions.hpp"
#include "core/atmosphere/us_standard_atmosphere_1976.hpp"
#include "core/dynamics/equations_of_motion.hpp"
#include "core/numerics/cubic_spline.hpp"
#include "core/vehicle/vehicle.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

constexpr const char* kName = "saturn-c5-like";
constexpr std::array<double, 8> kBandTimes = {30, 40, 50, 60, 70, 80, 90, 100};

const vehicle::Vehicle& c5() {
  static const auto v = catalog_vehicle(kName);
  if (!v) throw std::runtime_error("catalog vehicle saturn-c5-like is missing");
  return *v;
}

const vehicle::VehicleBand& band(double t) {
  const auto* b = c5().band_at(t);
  if (!b) throw std::runtime_error("no band at " + std::to_string(t) + " s");
  return *b;
}

void expect_rel(double actual, double expected, double rel, const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), rel * std::abs(expected))
      << what << ": actual " << actual << ", expected " << expected << " (rel tol " << rel << ")";
}

using testing::problem_from;

// Routh array test: every root of sum_k c[k] s^k in the open left half plane.
bool hurwitz(const std::array<double, 7>& c) {
  // Rows of the Routh array, highest power first.
  const int n = 6;
  std::vector<std::vector<double>> rows(n + 1, std::vector<double>(n / 2 + 2, 0.0));
  for (int k = 0; k <= n; ++k) rows[k % 2][k / 2] = c[n - k];
  for (int r = 2; r <= n; ++r) {
    const double pivot = rows[r - 1][0];
    if (pivot == 0.0) return false;
    for (std::size_t j = 0; j + 1 < rows[r].size(); ++j) {
      rows[r][j] = (pivot * rows[r - 2][j + 1] - rows[r - 2][0] * rows[r - 1][j + 1]) / pivot;
    }
  }
  for (int r = 0; r <= n; ++r) {
    if (!(rows[r][0] > 0.0)) return false;
  }
  return true;
}

TEST(CatalogVehicle, IsListedAndHasEightTenSecondBandsValidPlusMinusFive) {
  const auto names = catalog_vehicle_names();
  EXPECT_NE(std::find(names.begin(), names.end(), kName), names.end());
  ASSERT_NE(catalog_vehicle_document(kName), nullptr);
  EXPECT_EQ(catalog_vehicle("no-such-vehicle"), nullptr);
  EXPECT_EQ(catalog_vehicle_document("no-such-vehicle"), nullptr);

  const auto& v = c5();
  EXPECT_EQ(v.name, kName);
  ASSERT_EQ(v.bands.size(), kBandTimes.size());
  for (std::size_t i = 0; i < kBandTimes.size(); ++i) {
    const auto& b = v.bands[i];
    EXPECT_DOUBLE_EQ(b.flight_time_s, kBandTimes[i]);
    EXPECT_DOUBLE_EQ(b.valid_from_s, kBandTimes[i] - 5.0) << "band " << kBandTimes[i];
    EXPECT_DOUBLE_EQ(b.valid_to_s, kBandTimes[i] + 5.0) << "band " << kBandTimes[i];
    EXPECT_EQ(v.band_at(kBandTimes[i]), &b);
  }
  EXPECT_EQ(v.band_at(35.0), nullptr);
}

TEST(CatalogVehicle, FlowFollowsUsStandardAtmosphere1976) {
  for (double t : kBandTimes) {
    const auto& b = band(t);
    const auto air = atmosphere::us_standard_atmosphere_1976(b.altitude_m);
    const std::string at = "band " + std::to_string(static_cast<int>(t)) + " s";
    expect_rel(b.velocity_mps, b.mach * air.speed_of_sound_mps, 1e-6, at + " U = M a(h)");
    expect_rel(b.dynamic_pressure_pa, 0.5 * air.density_kgpm3 * b.velocity_mps * b.velocity_mps, 1e-6,
               at + " q = rho(h) U^2 / 2");
  }
}

TEST(CatalogVehicle, MachAndAltitudeIncreaseWithFlightTime) {
  for (std::size_t i = 1; i < kBandTimes.size(); ++i) {
    EXPECT_GT(band(kBandTimes[i]).mach, band(kBandTimes[i - 1]).mach) << "band " << kBandTimes[i];
    EXPECT_GT(band(kBandTimes[i]).altitude_m, band(kBandTimes[i - 1]).altitude_m) << "band " << kBandTimes[i];
  }
  // CR-326 §III.B: M = 1.345 at 70 s.
  EXPECT_NEAR(band(70).mach, 1.345, 1e-9);
}

TEST(CatalogVehicle, BandAltitudesAreTableTwoWindowEdges) {
  EXPECT_NEAR(band(60).altitude_m, 7104.0, 1e-6 * 7104.0);
  EXPECT_NEAR(band(70).altitude_m, 10200.0, 1e-6 * 10200.0);
}

TEST(CatalogVehicle, ModesAreNormalizedAtTheGimbalAndPhysical) {
  const auto& v = c5();
  const double length = v.body.length_m();
  const json& doc = *catalog_vehicle_document(kName);
  for (std::size_t i = 0; i < v.bands.size(); ++i) {
    const auto& b = v.bands[i];
    const std::string at = "band " + std::to_string(static_cast<int>(b.flight_time_s)) + " s";
    ASSERT_GE(b.bending_modes.size(), 2u) << at;
    ASSERT_GE(b.slosh_modes.size(), 2u) << at;
    for (std::size_t m = 0; m < b.bending_modes.size(); ++m) {
      const auto& mode = b.bending_modes[m];
      EXPECT_GT(mode.frequency_hz, 0.0) << at << " mode " << m + 1;
      EXPECT_GT(mode.generalized_mass_kg, 0.0) << at << " mode " << m + 1;
      EXPECT_GE(mode.damping_ratio, 0.0) << at << " mode " << m + 1;
      EXPECT_NEAR(mode.shape.value(b.gimbal_station_m), 1.0, 1e-9) << at << " mode " << m + 1;
      // The data itself is normalized (not only the parsed shape, which ModeShape rescales).
      const auto& raw = doc.at("bands").at(i).at("bending_modes").at(m).at("shape");
      const numerics::CubicSpline spline(raw.at("stations_m").get<std::vector<double>>(),
                                         raw.at("deflections").get<std::vector<double>>());
      EXPECT_NEAR(spline.value(b.gimbal_station_m), 1.0, 1e-9) << at << " mode " << m + 1 << " (catalog data)";
      // Tabulated over the whole body.
      EXPECT_LE(mode.shape.stations_m().front(), 0.0) << at << " mode " << m + 1;
      EXPECT_GE(mode.shape.stations_m().back(), length) << at << " mode " << m + 1;
    }
    if (b.bending_modes.size() >= 2) {
      EXPECT_LT(b.bending_modes[0].frequency_hz, b.bending_modes[1].frequency_hz) << at;
    }
    for (std::size_t s = 0; s < b.slosh_modes.size(); ++s) {
      const auto& sl = b.slosh_modes[s];
      EXPECT_GT(sl.mass_kg, 0.0) << at << " slosh " << s + 1;
      EXPECT_GT(sl.frequency_hz, 0.0) << at << " slosh " << s + 1;
      EXPECT_GE(sl.damping_ratio, 0.0) << at << " slosh " << s + 1;
      EXPECT_GE(sl.station_m, 0.0) << at << " slosh " << s + 1;
      EXPECT_LE(sl.station_m, length) << at << " slosh " << s + 1;
    }
  }
}

TEST(CatalogVehicle, MassPropertiesStationsThrustAndControlArePlausible) {
  const auto& v = c5();
  const double length = v.body.length_m();
  for (const auto& b : v.bands) {
    const std::string at = "band " + std::to_string(static_cast<int>(b.flight_time_s)) + " s";
    EXPECT_GT(b.mass_kg, 0.0) << at;
    EXPECT_GT(b.pitch_inertia_kgm2, 0.0) << at;
    EXPECT_GT(b.thrust_n, 0.0) << at;
    EXPECT_GT(b.swivel_thrust_fraction, 0.0) << at;
    EXPECT_LE(b.swivel_thrust_fraction, 1.0) << at;
    for (double x : {b.cg_station_m, b.gimbal_station_m, b.control.attitude_sensor_station_m,
                     b.control.flow_sensor_station_m}) {
      EXPECT_GE(x, 0.0) << at;
      EXPECT_LE(x, length) << at;
    }
    EXPECT_DOUBLE_EQ(b.control.abar[0], 1.0) << at;
    for (std::size_t k = 0; k < b.control.abar.size(); ++k) EXPECT_GT(b.control.abar[k], 0.0) << at << " abar " << k;
    EXPECT_TRUE(hurwitz(b.control.abar)) << at << ": the control/actuator polynomial has a root with Re >= 0";
    EXPECT_GT(b.control.a0, 0.0) << at;
    EXPECT_GT(b.control.a1, 0.0) << at;
  }
  // Mass decreases as propellant burns; thrust rises with altitude.
  for (std::size_t i = 1; i < v.bands.size(); ++i) {
    EXPECT_LT(v.bands[i].mass_kg, v.bands[i - 1].mass_kg);
    EXPECT_GT(v.bands[i].thrust_n, v.bands[i - 1].thrust_n);
  }
}

TEST(CatalogVehicle, Rk4ScheduleIsTableOne) {
  struct Row {
    double t, dt1, t1, dt2, t2, dt3;
  };
  const Row table[] = {{30, 0.0005, 0.02, 0.001, 0.75, 0.004}, {40, 0.0005, 0.02, 0.001, 0.60, 0.004},
                       {50, 0.0005, 0.02, 0.001, 0.50, 0.004}, {60, 0.0005, 0.02, 0.001, 0.45, 0.003},
                       {70, 0.0005, 0.03, 0.001, 0.40, 0.003}, {80, 0.0005, 0.03, 0.001, 0.40, 0.004},
                       {90, 0.0005, 0.04, 0.001, 0.35, 0.004}, {100, 0.0005, 0.05, 0.001, 0.35, 0.004}};
  for (const auto& row : table) {
    const auto& s = band(row.t).rk4_schedule;
    const std::string at = "band " + std::to_string(static_cast<int>(row.t)) + " s";
    EXPECT_NEAR(s.dt1_s, row.dt1, 1e-12) << at;
    EXPECT_NEAR(s.t1_s, row.t1, 1e-12) << at;
    EXPECT_NEAR(s.dt2_s, row.dt2, 1e-12) << at;
    EXPECT_NEAR(s.t2_s, row.t2, 1e-12) << at;
    EXPECT_NEAR(s.dt3_s, row.dt3, 1e-12) << at;
  }
}

TEST(CatalogVehicle, WindWindowsAreTableTwo) {
  struct Row {
    double t, from, to, h_from, h_to, increment;
  };
  const Row table[] = {{50, 45, 60, 3594, 7104, 8.33},
                       {60, 55, 70, 5787, 10200, 12.5},
                       {70, 65, 80, 8573, 13940, 12.5},
                       {80, 75, 90, 11987, 18361, 12.5},
                       {90, 85, 92.5, 16063, 19525, 12.5}};
  for (const auto& row : table) {
    const auto& b = band(row.t);
    const std::string at = "band " + std::to_string(static_cast<int>(row.t)) + " s";
    ASSERT_TRUE(b.wind_window.has_value()) << at;
    const auto& w = *b.wind_window;
    EXPECT_NEAR(w.from_s, row.from, 1e-9) << at;
    EXPECT_NEAR(w.to_s, row.to, 1e-9) << at;
    EXPECT_NEAR(w.altitude_from_m, row.h_from, 1e-6) << at;
    EXPECT_NEAR(w.altitude_to_m, row.h_to, 1e-6) << at;
    EXPECT_NEAR(w.response_increment_m, row.increment, 1e-9) << at;
    // The window covers the band's own validity interval.
    EXPECT_LE(w.from_s, b.valid_from_s) << at;
    EXPECT_GE(w.to_s, b.flight_time_s) << at;
  }
  for (double t : {30.0, 40.0, 100.0}) EXPECT_FALSE(band(t).wind_window.has_value()) << "band " << t << " s";
}

TEST(CatalogVehicle, PenetrationTimingAtSeventySecondsIsCr326SectionIIIB) {
  const auto& b = band(70);
  std::vector<geometry::ModeShape> shapes;
  for (const auto& m : b.bending_modes) shapes.push_back(m.shape);
  const aero::GrowthFunctions growth(c5().body, {b.mach, b.velocity_mps, b.dynamic_pressure_pa}, b.cg_station_m,
                                     shapes);
  const auto e = growth.events();
  const std::vector<double> entries = {0.0, 0.0216, 0.0500, 0.0930};
  ASSERT_EQ(e.region_entry_s.size(), entries.size());
  ASSERT_EQ(e.region_exit_s.size(), entries.size());
  EXPECT_NEAR(e.region_entry_s[0], 0.0, 1e-9);
  for (std::size_t i = 1; i < entries.size(); ++i) {
    expect_rel(e.region_entry_s[i], entries[i], 0.01, "region " + std::to_string(i + 1) + " entry");
  }
  expect_rel(e.region_exit_s.back(), 0.1065, 0.01, "last region exit");
  expect_rel(e.total_immersion_s, 0.2629, 0.01, "total immersion");
  expect_rel(growth.steady_time_s(aero::Representation::PurePenetration), 0.1065, 0.01, "PP steady time");
}

// --- inline vehicles -------------------------------------------------------------------------

json growth_job(const json& vehicle) {
  return {{"kind", "growth_functions"}, {"vehicle", vehicle}, {"flight_time_s", 70}, {"aero", {"PWLG", "PP", "II"}},
          {"input", "step"},           {"t_end_s", 0.2},      {"dt_s", 0.002}};
}

TEST(CatalogVehicle, InlineCatalogDocumentGivesTheSameResultAsTheName) {
  const json by_name = run_job(growth_job(kName));
  const json inline_result = run_job(growth_job(*catalog_vehicle_document(kName)));
  // Everything but the reported name must be identical (same parser, same numbers).
  json a = by_name, b = inline_result;
  EXPECT_EQ(a.at("vehicle"), kName);
  a.erase("vehicle");
  b.erase("vehicle");
  EXPECT_EQ(a, b) << json::diff(a, b).dump(1).substr(0, 2000);
  EXPECT_EQ(a.at("series").at("PWLG").at("N").size(), 101u);
}

// A job that names its bands gets a vehicle of those bands alone, read from their own text:
// band for band what the whole vehicle holds (every field a kernel's cache key covers, the
// model's matrices bit for bit), in the catalog's order, whether or not the whole vehicle has
// been read; a time that is no band's gets the whole vehicle, whose problem lists every band.
TEST(CatalogVehicle, AJobOfNamedBandsGetsThoseBandsAsTheWholeVehicleHasThem) {
  const json job = {{"vehicle", kName}, {"flight_times_s", {70.0, 40.0}}, {"flight_time_s", 90.0}};
  const auto two = resolve_job_vehicle(job, "flight_times_s");
  ASSERT_EQ(two->bands.size(), 2u);
  EXPECT_EQ(two->bands[0].flight_time_s, 40.0);
  EXPECT_EQ(two->bands[1].flight_time_s, 70.0);
  const auto one = resolve_job_vehicle(job, "flight_time_s");
  ASSERT_EQ(one->bands.size(), 1u);
  EXPECT_EQ(one->bands[0].flight_time_s, 90.0);
  for (const auto& subset : {two, one}) {
    EXPECT_EQ(subset->name, c5().name);
    EXPECT_EQ(subset->description, c5().description);
    EXPECT_EQ(subset->body.stations_m(), c5().body.stations_m());
    EXPECT_EQ(subset->body.radii_m(), c5().body.radii_m());
    ASSERT_EQ(subset->stations.size(), c5().stations.size());
    for (std::size_t i = 0; i < subset->stations.size(); ++i) {
      EXPECT_EQ(subset->stations[i].name, c5().stations[i].name);
      EXPECT_EQ(subset->stations[i].station_m, c5().stations[i].station_m);
    }
    for (const auto& b : subset->bands) {
      const auto& whole = band(b.flight_time_s);
      EXPECT_EQ(band_key_material(*subset, b), band_key_material(c5(), whole)) << b.flight_time_s;
      const auto sys = dynamics::assemble_equations_of_motion(b, subset->body).state_space();
      const auto expected = dynamics::assemble_equations_of_motion(whole, c5().body).state_space();
      EXPECT_TRUE(sys.F == expected.F && sys.G == expected.G) << b.flight_time_s;
      for (std::size_t m = 0; m < b.bending_modes.size(); ++m) {
        for (double x = 0.0; x <= c5().body.length_m(); x += 3.7) {
          EXPECT_EQ(b.bending_modes[m].shape.value(x), whole.bending_modes[m].shape.value(x));
          EXPECT_EQ(b.bending_modes[m].shape.slope(x), whole.bending_modes[m].shape.slope(x));
        }
      }
    }
  }
  // Once the whole vehicle is read (c5() above), the bands are its own, the same numbers.
  const auto again = resolve_job_vehicle(job, "flight_times_s");
  ASSERT_EQ(again->bands.size(), 2u);
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_EQ(band_key_material(*again, again->bands[b]), band_key_material(*two, two->bands[b]));
  }
  // The whole vehicle: no field named, a time that is no band's, a field that is not times.
  EXPECT_EQ(resolve_job_vehicle(job)->bands.size(), kBandTimes.size());
  EXPECT_EQ(resolve_job_vehicle(job, "coordinates")->bands.size(), kBandTimes.size());
  const json stray = {{"vehicle", kName}, {"flight_times_s", {70.0, 75.0}}};
  const auto all = resolve_job_vehicle(stray, "flight_times_s");
  EXPECT_EQ(all->bands.size(), kBandTimes.size());
  const auto p = problem_from([&] { (void)resolve_band_at(*all, 75.0, "/flight_times_s/1"); });
  EXPECT_EQ(p.pointer, "/flight_times_s/1");
  EXPECT_NE(p.detail.find("30, 40, 50, 60, 70, 80, 90, 100"), std::string::npos) << p.detail;
}

TEST(CatalogVehicle, InlineVehicleWithNegativeBandMassIs422AtTheField) {
  json doc = *catalog_vehicle_document(kName);
  doc["bands"][3]["mass_kg"] = -1.0;
  const auto p = problem_from([&] { run_job(growth_job(doc)); });
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/vehicle/bands/3/mass_kg");
}

// Found by the job fuzzer: a number where the name is a string was a 500 (json type_error).
TEST(CatalogVehicle, InlineVehicleWithANonStringNameIs422AtTheField) {
  json doc = *catalog_vehicle_document(kName);
  doc["name"] = 7;
  auto p = problem_from([&] { run_job(growth_job(doc)); });
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/vehicle/name");
  doc["name"] = "x";
  doc["description"] = json::array();
  p = problem_from([&] { run_job(growth_job(doc)); });
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/vehicle/description");
}

TEST(CatalogVehicle, InlineVehicleWithNonIncreasingBodyStationsIs422AtTheBody) {
  json doc = *catalog_vehicle_document(kName);
  doc["body"]["stations_m"][4] = doc["body"]["stations_m"][3];
  const auto p = problem_from([&] { run_job(growth_job(doc)); });
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/vehicle/body/stations_m/4");
}

TEST(CatalogVehicle, InlineVehicleWithModeShapeZeroAtTheGimbalIs422AtTheShape) {
  json doc = *catalog_vehicle_document(kName);
  auto& shape = doc["bands"][3]["bending_modes"][0]["shape"];
  const double gimbal = doc["bands"][3]["gimbal_station_m"].get<double>();
  const auto& stations = shape["stations_m"];
  bool found = false;
  for (std::size_t k = 0; k < stations.size(); ++k) {
    if (stations[k].get<double>() == gimbal) {
      shape["deflections"][k] = 0.0;  // finite, only zero where the shape is normalized
      found = true;
    }
  }
  ASSERT_TRUE(found) << "the gimbal station is not a knot of the catalog mode shape";
  const auto p = problem_from([&] { run_job(growth_job(doc)); });
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer.rfind("/vehicle/bands/3/bending_modes/0/shape", 0), 0u) << p.pointer;
}

}  // namespace
}  // namespace aeroresp::api

namespace aeroresp::api {
namespace {

TEST(InlineVehicle, MisspeltFieldIs422AtThatField) {
  nlohmann::json doc = *catalog_vehicle_document("saturn-c5-like");
  doc["bands"][2]["swivel_thrust_fractoin"] = 0.5;
  const nlohmann::json job = {{"kind", "growth_functions"}, {"vehicle", doc}, {"flight_time_s", 70}, {"input", "step"},
                              {"t_end_s", 0.1}, {"dt_s", 0.01}};
  try {
    run_job(job);
    FAIL() << "a misspelt field must be rejected";
  } catch (const ProblemError& e) {
    EXPECT_EQ(e.problem().status, 422);
    EXPECT_EQ(e.problem().pointer, "/vehicle/bands/2/swivel_thrust_fractoin");
  }
}

}  // namespace
}  // namespace aeroresp::api
