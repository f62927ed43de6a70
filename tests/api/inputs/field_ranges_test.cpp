// The physical ranges of an inline vehicle's and an inline wind's numbers (schemas/
// definitions.schema.json, schemas/wind.schema.json, docs/reliability.md "Field ranges"): every
// catalog vehicle and wind, and every example, is inside them; 1e308, 5e-324 and -1e308 are
// refused at submission with a 422 at the field's pointer unless the field's range holds them,
// and a value well inside the range is accepted and runs to a finite result.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/jobs/job_cost.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/resources.hpp"
#include "api/validation/schema_validation.hpp"
#include "api/inputs/vehicle_json.hpp"
#include "api/inputs/wind_json.hpp"
#include "tests/api/problem_testing.hpp"

// A namespace of their own: the unity batches put these helpers beside other tests' (wind_job).
namespace aeroresp::api::field_ranges_test {
namespace {

using nlohmann::json;

json example_job(const std::string& name) { return json::parse(*resource("api/examples/" + name + ".json")); }

// The impulse-response job the vehicle cases submit: the catalog vehicle inline, one band, a
// short record (a run is a few milliseconds).
json inline_vehicle_job() {
  json job = {{"kind", "impulse_response"}, {"flight_time_s", 70}, {"input", "impulse"}, {"duration_s", 2},
              {"output_dt_s", 0.1}};
  json vehicle = *catalog_vehicle_document("saturn-c5-like");
  json kept = json::array();
  for (const json& band : vehicle.at("bands")) {
    if (band.at("flight_time_s") == 70) kept.push_back(band);
  }
  vehicle["bands"] = kept;
  job["vehicle"] = vehicle;
  return job;
}

// A field of the job and its documented range; `inside` is a value well inside the range that
// the vehicle it is put in stays physical with (a station on the body, a time in the band).
struct RangedField {
  std::string pointer;
  double lo, hi;
  bool lo_exclusive;
  double inside;
};

// Every numeric field an inline vehicle has (its arrays by their first element), as the band at
// index 0 of the job's vehicle.
std::vector<RangedField> vehicle_fields() {
  const std::string b = "/vehicle/bands/0";
  return {
      {"/vehicle/body/stations_m/1", 0, 1000, false, 1.2},
      {"/vehicle/body/radii_m/1", 0, 100, false, 0.4},
      {"/vehicle/stations/1/station_m", 0, 1000, false, 30.0},
      {b + "/flight_time_s", 0, 1e5, false, 71.0},
      {b + "/valid_from_s", -1e5, 1e5, false, 60.0},
      {b + "/valid_to_s", -1e5, 2e5, false, 80.0},
      {b + "/altitude_m", 0, 1e6, false, 11000.0},
      {b + "/mach", 0.01, 50, false, 1.5},
      {b + "/velocity_mps", 1, 2e4, false, 450.0},
      {b + "/dynamic_pressure_pa", 0, 1e7, false, 30000.0},
      {b + "/density_kgpm3", 0, 100, false, 0.3},
      {b + "/speed_of_sound_mps", 100, 5000, false, 300.0},
      {b + "/mass_kg", 0.01, 1e8, false, 2.0e6},
      {b + "/pitch_inertia_kgm2", 1e-6, 1e13, false, 8.0e8},
      {b + "/cg_station_m", 0, 1000, false, 75.0},
      {b + "/thrust_n", 0, 1e9, false, 3.6e7},
      {b + "/swivel_thrust_fraction", 0, 1, false, 0.5},
      {b + "/gimbal_station_m", 0, 1000, false, 104.0},
      {b + "/gravity_mps2", 0, 100, false, 9.0},
      {b + "/axial_acceleration_mps2", -1000, 1000, false, 20.0},
      {b + "/bending_modes/0/frequency_hz", 0.001, 1e4, false, 1.3},
      {b + "/bending_modes/0/damping_ratio", 0, 1, false, 0.02},
      {b + "/bending_modes/0/generalized_mass_kg", 1e-6, 1e12, false, 1.1e6},
      {b + "/bending_modes/0/shape/stations_m/0", -1000, 1000, false, -0.5},
      {b + "/bending_modes/0/shape/deflections/0", -1e6, 1e6, false, 7.1},
      {b + "/bending_modes/0/bending_moment/stations_m/0", -1000, 1000, false, -0.5},
      {b + "/bending_modes/0/bending_moment/moment_nm/5", -1e15, 1e15, false, 1000.0},
      {b + "/slosh_modes/0/mass_kg", 1e-6, 1e8, false, 1.0e5},
      {b + "/slosh_modes/0/station_m", 0, 1000, false, 90.0},
      {b + "/slosh_modes/0/frequency_hz", 0.001, 1000, false, 0.5},
      {b + "/slosh_modes/0/damping_ratio", 0, 1, false, 0.05},
      {b + "/control/a0", -1000, 1000, false, 1.2},
      {b + "/control/a1_s", -1000, 1000, false, 0.8},
      {b + "/control/b0", -1000, 1000, false, 0.1},
      {b + "/control/abar/3", 0, 1e12, false, 0.002},
      {b + "/control/attitude_sensor_station_m", 0, 1000, false, 40.0},
      {b + "/control/flow_sensor_station_m", 0, 1000, false, 1.0},
      {b + "/engine/mass_kg", 0, 1e7, false, 5000.0},
      {b + "/engine/first_moment_kgm", -1e9, 1e9, false, 2000.0},
      {b + "/engine/inertia_kgm2", 0, 1e11, false, 4000.0},
      {b + "/engine/compliance_stiffness_nm_per_rad", 1, 1e13, false, 5.0e8},
      {b + "/engine/compliance_damping_nms_per_rad", 0, 1e13, false, 1.0e6},
      {b + "/rk4_schedule/dt1_s", 1e-6, 1, false, 0.0004},
      {b + "/rk4_schedule/t1_s", 1e-6, 1000, false, 0.03},
      {b + "/rk4_schedule/dt2_s", 1e-6, 1, false, 0.002},
      {b + "/rk4_schedule/t2_s", 1e-6, 1000, false, 0.5},
      {b + "/rk4_schedule/dt3_s", 1e-6, 1, false, 0.005},
      {b + "/wind_window/from_s", 0, 1e5, false, 62.0},
      {b + "/wind_window/to_s", 0, 1e5, false, 80.0},
      {b + "/wind_window/altitude_from_m", -1000, 1e6, false, 9000.0},
      {b + "/wind_window/altitude_to_m", -1000, 1e6, false, 14000.0},
      {b + "/wind_window/response_increment_m", 0.1, 1e4, false, 25.0},
  };
}

bool in_range(const RangedField& f, double x) { return (f.lo_exclusive ? x > f.lo : x >= f.lo) && x <= f.hi; }

// The job with `value` at `pointer`, the objects on the way made when the catalog has none
// (engine compliance, the 70 s band's wind window).
json with_value(json job, const std::string& pointer, double value) {
  job[json::json_pointer(pointer)] = value;
  return job;
}

json vehicle_job_for(const RangedField& f) {
  json job = inline_vehicle_job();
  json& band = job["vehicle"]["bands"][0];
  if (f.pointer.find("/wind_window/") != std::string::npos) {
    band["wind_window"] = {{"from_s", 65}, {"to_s", 75}, {"altitude_from_m", 10000}, {"altitude_to_m", 13000},
                           {"response_increment_m", 12.5}};
  }
  if (f.pointer.find("/engine/compliance") != std::string::npos) {
    band["engine"]["compliance_stiffness_nm_per_rad"] = 5.0e8;
    band["engine"]["inertia_kgm2"] = 4000.0;  // a compliant linkage needs the engine's inertia
    band["engine"]["compliance_damping_nms_per_rad"] = 1.0e6;
  }
  return job;
}

void expect_refused_at(const json& job, const std::string& pointer, const std::string& what) {
  const Problem p = testing::problem_from([&] { validate_job(job, JobLimits{}); });
  EXPECT_EQ(p.status, 422) << what << ": " << p.type << " " << p.detail;
  EXPECT_EQ(p.pointer, pointer) << what << ": " << p.type << " " << p.detail;
}

bool all_finite(const json& value) {
  if (value.is_number_float()) return std::isfinite(value.get<double>());
  if (value.is_structured()) {
    for (const auto& element : value) {
      if (!all_finite(element)) return false;
    }
  }
  return true;
}

TEST(FieldRanges, EveryCatalogVehicleInlineIsInsideTheSchemaRanges) {
  for (const std::string& name : catalog_vehicle_names()) {
    json job = example_job("impulse_response");
    job["vehicle"] = *catalog_vehicle_document(name);
    EXPECT_NO_THROW(validate_job(job, JobLimits{})) << name;
  }
  // Every kind that takes a vehicle, with the catalog's inline.
  for (const char* kind : {"growth_functions", "gust_sweep", "impulse_response", "trajectory_response",
                           "turbulence_response", "wind_ensemble", "wind_response"}) {
    json job = example_job(kind);
    job["vehicle"] = *catalog_vehicle_document("saturn-c5-like");
    EXPECT_NO_THROW(validate_job_request(job)) << kind;
  }
}

TEST(FieldRanges, EveryCatalogWindAndModelIsInsideTheSchemaRanges) {
  for (const std::string& name : catalog_wind_names()) {
    const json& doc = *catalog_wind_document(name);
    json spec = doc;
    if (doc.contains("generator_model")) {
      spec = {{"model", doc.at("generator_model")}};
      spec["model"]["shear_rms_mps"] = 2.0;  // the generator's required input
    }
    EXPECT_NO_THROW(validate_against_schema(spec, "schemas/wind.schema.json")) << name;
    json job = example_job("wind_response");
    job["flight_times_s"] = {70};
    job["wind"] = spec;
    EXPECT_NO_THROW(validate_job(job, JobLimits{})) << name;
  }
}

TEST(FieldRanges, EveryExampleIsInsideTheRanges) {
  for (const std::string_view name : resource_names("api/examples/")) {
    const json job = json::parse(*resource(name));
    EXPECT_NO_THROW(validate_job(job, JobLimits{})) << name;
  }
}

// 1e308, 5e-324 and -1e308 at every field: refused at its pointer unless its range holds the
// value (5e-324 is a valid damping ratio, thrust or gain).
TEST(FieldRanges, AbsurdVehicleNumbersAreRefusedAtTheirPointer) {
  for (const RangedField& f : vehicle_fields()) {
    for (const double x : {1e308, 5e-324, -1e308}) {
      const json job = with_value(vehicle_job_for(f), f.pointer, x);
      if (in_range(f, x)) continue;  // the schema admits it; what the reader says is below
      expect_refused_at(job, f.pointer, f.pointer + " = " + std::to_string(x));
    }
  }
}

// What the schema admits but the vehicle cannot be: relations between fields, at the field.
TEST(FieldRanges, RelationsBetweenVehicleFieldsAreRefusedAtTheField) {
  const std::string b = "/vehicle/bands/0";
  const json base = inline_vehicle_job();
  const double length = base.at("vehicle").at("body").at("stations_m").back().get<double>();
  struct Case {
    std::string pointer;
    double value;
  };
  const std::vector<Case> cases = {
      {b + "/cg_station_m", length + 1.0},
      {b + "/gimbal_station_m", 1000.0},
      {b + "/slosh_modes/0/station_m", 500.0},
      {b + "/control/attitude_sensor_station_m", length + 0.5},
      {b + "/control/flow_sensor_station_m", 999.0},
      {"/vehicle/stations/1/station_m", 900.0},
      {b + "/valid_from_s", 71.0},     // after the band's own time
      {b + "/valid_to_s", 69.0},       // before it
      {"/vehicle/body/stations_m/3", 1.0},  // not increasing
      {"/vehicle/body/stations_m/0", 1.0},  // the body starts at the nose (the core's rule)
      {b + "/bending_modes/0/shape/stations_m/2", 0.0},
      {b + "/bending_modes/0/bending_moment/stations_m/2", 0.0},
      {b + "/control/abar/6", 1e-30},  // an actuator time scale of 1e-5 s
      {b + "/control/abar/6", 0.0},    // not sixth order
      {b + "/control/abar/0", 0.0},
      {b + "/rk4_schedule/t2_s", 0.01},   // before t1_s
      {b + "/rk4_schedule/dt1_s", 0.5},   // beyond t1_s
  };
  json compliant = base;
  compliant["vehicle"]["bands"][0]["engine"]["compliance_stiffness_nm_per_rad"] = 5.0e8;
  expect_refused_at(compliant, b + "/engine/inertia_kgm2", "a compliant linkage without the engine's inertia");
  for (const Case& c : cases) {
    expect_refused_at(with_value(base, c.pointer, c.value), c.pointer, c.pointer + " = " + std::to_string(c.value));
  }
  json window = base;
  window["vehicle"]["bands"][0]["wind_window"] = {{"from_s", 75}, {"to_s", 65}, {"altitude_from_m", 10000},
                                                  {"altitude_to_m", 13000}, {"response_increment_m", 12.5}};
  expect_refused_at(window, b + "/wind_window/to_s", "window to_s before from_s");
  window["vehicle"]["bands"][0]["wind_window"]["to_s"] = 80;
  window["vehicle"]["bands"][0]["wind_window"]["altitude_to_m"] = 9000;
  expect_refused_at(window, b + "/wind_window/altitude_to_m", "window altitude_to_m below altitude_from_m");
}

// A value well inside each field's range is admitted and the job runs to a finite result.
TEST(FieldRanges, ValuesInsideTheRangesRunToFiniteResults) {
  for (const RangedField& f : vehicle_fields()) {
    ASSERT_TRUE(in_range(f, f.inside)) << f.pointer;
    json job = with_value(vehicle_job_for(f), f.pointer, f.inside);
    if (f.pointer == "/vehicle/bands/0/flight_time_s") job["flight_time_s"] = f.inside;  // the band asked for
    ASSERT_NO_THROW(validate_job(job, JobLimits{})) << f.pointer;
    json result;
    ASSERT_NO_THROW(result = run_job(job)) << f.pointer;
    EXPECT_TRUE(all_finite(result)) << f.pointer;
    EXPECT_NO_THROW(checked_result_text(result, 0.0)) << f.pointer;
  }
}

// The wind's fields: every kind of inline wind, in a wind_response job.
struct WindCase {
  json spec;
  std::string field;  // pointer inside the spec
  double lo, hi;
  bool lo_exclusive;
  double inside;
};

std::vector<WindCase> wind_cases() {
  const json table = {{"altitude_m", {0, 5000, 10000, 15000, 20000, 25000}},
                      {"wind_mps", {2, 10, 30, 45, 20, 8}},
                      {"max_gap_m", 6000}};
  const json components = {{"altitude_m", {0, 5000, 10000, 15000, 20000, 25000}},
                           {"u_mps", {2, 10, 30, 45, 20, 8}},
                           {"v_mps", {0, 1, 2, 3, 2, 1}},
                           {"heading_deg", 90},
                           {"max_gap_m", 6000}};
  const json sinusoid = {{"builder", "sinusoidal"}, {"amplitude_mps", 10}, {"wavelength_m", 300},
                         {"start_altitude_m", 10000}, {"from_m", 0}, {"to_m", 25000}, {"steady_mps", 5},
                         {"step_m", 25}};
  const json cosine = {{"builder", "one_minus_cosine"}, {"peak_mps", 20}, {"length_m", 1000},
                       {"start_altitude_m", 10000}, {"from_m", 0}, {"to_m", 25000}};
  const json step = {{"builder", "step"}, {"magnitude_mps", 15}, {"start_altitude_m", 11000}, {"from_m", 0},
                     {"to_m", 25000}};
  const json model = {{"model",
                       {{"seed", 3}, {"from_m", 0}, {"to_m", 25000}, {"step_m", 25}, {"peak_mps", 40},
                        {"peak_altitude_m", 12000}, {"background_mps", 5}, {"width_below_m", 3500},
                        {"width_above_m", 2500}, {"rms_mps", 2}, {"longest_wavelength_m", 5000},
                        {"transition_wavelength_m", 150}, {"shortest_wavelength_m", 60}}}};
  return {
      {table, "/altitude_m/1", -1000, 1e6, false, 6000},
      {table, "/wind_mps/2", -1000, 1000, false, -25},
      {table, "/max_gap_m", 0.001, 1e6, false, 8000},
      {components, "/u_mps/3", -1000, 1000, false, 40},
      {components, "/v_mps/3", -1000, 1000, false, -4},
      {components, "/heading_deg", -360, 360, false, 100},
      {sinusoid, "/amplitude_mps", -1000, 1000, false, 12},
      {sinusoid, "/steady_mps", -1000, 1000, false, 3},
      {sinusoid, "/wavelength_m", 0.1, 1e6, false, 500},
      {sinusoid, "/start_altitude_m", -1000, 1e6, false, 9000},
      {sinusoid, "/step_m", 0.01, 1e5, false, 20},
      {cosine, "/peak_mps", -1000, 1000, false, 25},
      {cosine, "/length_m", 0.1, 1e6, false, 800},
      {step, "/magnitude_mps", -1000, 1000, false, -10},
      {model, "/model/peak_mps", -1000, 1000, false, 45},
      {model, "/model/peak_altitude_m", -1000, 1e6, false, 13000},
      {model, "/model/background_mps", -1000, 1000, false, 4},
      {model, "/model/width_below_m", 0.1, 1e6, false, 4000},
      {model, "/model/width_above_m", 0.1, 1e6, false, 2000},
      {model, "/model/rms_mps", 1e-6, 100, false, 2.5},
      {model, "/model/longest_wavelength_m", 0.1, 1e6, false, 6000},
      {model, "/model/transition_wavelength_m", 0.1, 1e6, false, 200},
      {model, "/model/shortest_wavelength_m", 0.1, 1e6, false, 70},
      {model, "/model/max_realization_shift_m", 0, 1e12, false, 10000},
  };
}

json wind_job(const json& spec) {
  json job = example_job("wind_response");
  job["flight_times_s"] = {70};
  job["wind"] = spec;
  return job;
}

TEST(FieldRanges, AbsurdWindNumbersAreRefusedAtTheirPointer) {
  for (const WindCase& c : wind_cases()) {
    for (const double x : {1e308, 5e-324, -1e308}) {
      const bool inside = (c.lo_exclusive ? x > c.lo : x >= c.lo) && x <= c.hi;
      if (inside) continue;
      const json job = with_value(wind_job(c.spec), "/wind" + c.field, x);
      expect_refused_at(job, "/wind" + c.field, c.field + " = " + std::to_string(x));
    }
  }
}

TEST(FieldRanges, WindValuesInsideTheRangesAreAdmitted) {
  for (const WindCase& c : wind_cases()) {
    const json job = with_value(wind_job(c.spec), "/wind" + c.field, c.inside);
    EXPECT_NO_THROW(validate_job(job, JobLimits{})) << c.field;
    EXPECT_NO_THROW(parse_wind(job.at("wind"), "/wind")) << c.field;
  }
}

// What no schema sees: an ensemble's list of profiles, a unit's conversion and text tables are
// ranged by the wind reader, at the element.
TEST(FieldRanges, TheWindReaderRangesWhatTheSchemaDoesNotSee) {
  const json table = {{"altitude_m", {0, 500, 1000}}, {"wind_mps", {2, 1e5, 3}}};
  Problem p = testing::problem_from([&] { parse_wind(table, "/winds/profiles/4"); });
  EXPECT_EQ(p.pointer, "/winds/profiles/4/wind_mps/1") << p.detail;
  const json knots = {{"altitude", {0, 500, 1000}}, {"altitude_unit", "ft"}, {"wind", {2, 2000, 3}}, {"speed_unit", "kt"}};
  p = testing::problem_from([&] { parse_wind(knots, "/wind"); });
  EXPECT_EQ(p.pointer, "/wind/wind/1") << p.detail;  // 2000 kt is 1029 m/s
  p = testing::problem_from([&] {
    parse_wind(json{{"altitude_m", {0, 500, 1000}}, {"wind_mps", {2, 3, 4}}, {"max_gap_m", 1e-9}}, "/w");
  });
  EXPECT_EQ(p.pointer, "/w/max_gap_m") << p.detail;
  p = testing::problem_from([&] { parse_wind(json{{"csv", "altitude_m,wind_mps\n0,1\n500,2000\n"}}, "/wind"); });
  EXPECT_EQ(p.pointer, "/wind/csv") << p.detail;
  EXPECT_NE(p.detail.find("level 2"), std::string::npos) << p.detail;
}

}  // namespace
}  // namespace aeroresp::api::field_ranges_test
