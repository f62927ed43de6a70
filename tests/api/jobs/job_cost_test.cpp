// Submission-time validation and job cost: every poison, runaway or extreme job of the
// kind below is a 4xx problem from api::validate_job (what POST /v1/jobs and `aeroresp run` call
// before running), with the pointer of the field to change; the examples pass with their
// estimates well inside the default limits.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "api/jobs/job_cost.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "api/resources.hpp"
#include "tests/api/problem_testing.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_from;

json cost_example(const std::string& name) {
  const auto text = resource("api/examples/" + name);
  if (!text) throw std::runtime_error(name + " is not embedded");
  return json::parse(*text);
}

Problem refusal(const json& job, const JobLimits& limits = {}) {
  return problem_from([&] { validate_job(job, limits); });
}

void expect_refused(const json& job, int status, const std::string& slug, const std::string& pointer,
                    const JobLimits& limits = {}) {
  const Problem p = refusal(job, limits);
  EXPECT_EQ(p.status, status) << p.to_json().dump();
  EXPECT_EQ(p.type, problem_type(slug)) << p.to_json().dump();
  EXPECT_EQ(p.pointer, pointer) << p.to_json().dump();
}

constexpr double k2to31 = 2147483648.0;
constexpr double k2to53 = 9007199254740992.0;

TEST(JobCost, EveryExampleIsAdmittedWellInsideTheDefaultLimits) {
  const JobLimits limits;
  for (const std::string_view name : resource_names("api/examples/")) {
    const std::string file(name.substr(std::string_view("api/examples/").size()));
    SCOPED_TRACE(file);
    const JobEstimate e = validate_job(cost_example(file), limits);
    EXPECT_GT(e.work, 0.0);
    EXPECT_GT(e.result_bytes, 0.0);
    EXPECT_LT(e.work, limits.max_work / 100.0);
    EXPECT_LT(e.result_bytes, limits.max_result_bytes / 10.0);
    EXPECT_FALSE(e.work_pointer.empty());
  }
}

// The estimate follows the request's size: twice the speeds, twice the work and (nearly) twice
// the result; a second Mach number likewise.
TEST(JobCost, FlutterEstimateScalesWithSpeedsAndMachNumbers) {
  json job = cost_example("flutter.json");
  const JobEstimate one = estimate_job(job);
  job["speed"]["count"] = 2 * job["speed"]["count"].get<int>();
  const JobEstimate speeds = estimate_job(job);
  // work = fixed part (the modes, their identities, the comparison) + per Mach number and speed.
  const double per_speeds = speeds.work - one.work;
  EXPECT_GT(per_speeds, 0.0);
  EXPECT_GT(one.work, per_speeds);  // the fixed part is there
  job["mach"] = {0.0, 0.0};
  const JobEstimate machs = estimate_job(job);
  EXPECT_DOUBLE_EQ(machs.work - speeds.work, 2.0 * per_speeds);
  // Nearly: the model and units in the result do not double with the Mach numbers.
  EXPECT_GT(machs.result_bytes / speeds.result_bytes, 1.8);
  EXPECT_LE(machs.result_bytes / speeds.result_bytes, 2.0);
}

// The estimated result size against the real one: within a factor of two for every example
// (the limits are meant to catch orders of magnitude).
TEST(JobCost, ResultSizeEstimatesAreWithinAFactorOfTwoOfTheResults) {
  for (const char* name : {"flutter.json", "flutter_surface.json", "growth_functions.json", "gust_sweep.json",
                           "impulse_response.json", "extremes.json"}) {
    SCOPED_TRACE(name);
    const json job = cost_example(name);
    const double actual = static_cast<double>(run_job(job).dump().size());
    const double estimated = estimate_job(job).result_bytes;
    EXPECT_GT(estimated, 0.5 * actual);
    EXPECT_LT(estimated, 2.0 * actual);
  }
}

TEST(JobCost, ImpulseResponseWithATinyDurationIsRefusedNotASegfault) {
  const json job = {{"kind", "impulse_response"}, {"vehicle", "saturn-c5-like"}, {"flight_time_s", 70},
                    {"input", "impulse"}, {"duration_s", 1e-20}};
  expect_refused(job, 422, "invalid-value", "/duration_s");
  EXPECT_EQ(problem_from([&] { run_job(job); }).pointer, "/duration_s");  // the core's own check
}

TEST(JobCost, GustSweepModeBeyondIntIsRefusedNotWrapped) {
  for (const double mode : {k2to31, k2to53}) {
    json job = cost_example("gust_sweep.json");
    job["mode"] = static_cast<std::int64_t>(mode);
    expect_refused(job, 422, "invalid-value", "/mode");
    EXPECT_EQ(problem_from([&] { run_job(job); }).status, 422);
  }
}

TEST(JobCost, GrowthFunctionsOutputEveryOf2To53IsRefused) {
  json job = cost_example("growth_functions_impulse.json");
  job["output_every"] = static_cast<std::int64_t>(k2to53);
  expect_refused(job, 422, "invalid-value", "/output_every");
}

TEST(JobCost, FlutterSpeedsBeyondThePhysicalRangeAreRefused) {
  for (const double to : {k2to53, 1e308}) {
    json job = cost_example("flutter_surface.json");
    job["speed"]["to"] = to;
    // The schema's physical range refuses it first; the core's own check stays behind it.
    expect_refused(job, 422, "schema-violation", "/speed/to");
    EXPECT_EQ(problem_from([&] { estimate_job(job); }).type, problem_type("invalid-value"));
  }
}

TEST(JobCost, LongGustWavelengthsAreTooLargeNamingTheSweepEnd) {
  json job = cost_example("gust_sweep.json");
  job["wavelength_m"]["to"] = k2to31;
  expect_refused(job, 422, "job-too-large", "/wavelength_m/to");
}

TEST(JobCost, HundredMachNumbersTimesFiveThousandSpeedsIsTooLarge) {
  json job = cost_example("flutter.json");
  job["mach"] = json::array();
  for (int i = 0; i < 100; ++i) job["mach"].push_back(0.0);
  job["speed"]["count"] = 5000;
  const Problem p = refusal(job);
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.type, problem_type("job-too-large"));
  EXPECT_NE(p.detail.find("--max-result-mb"), std::string::npos) << p.detail;
  EXPECT_EQ(p.pointer, "/mach");
}

// An ensemble's cost is its profiles': twice the profiles, nearly twice the work (the kernels
// are shared); 100,000 generated profiles of five bands is refused at the count.
TEST(JobCost, WindEnsembleEstimateGrowsWithTheProfilesAndRefusesAHundredThousand) {
  json job = cost_example("wind_ensemble.json");
  job["flight_times_s"] = {70};
  const JobEstimate forty = estimate_job(job);
  job["winds"]["generator"]["count"] = 80;
  const JobEstimate eighty = estimate_job(job);
  EXPECT_GT(eighty.work / forty.work, 1.7);
  EXPECT_LT(eighty.work / forty.work, 2.0);
  EXPECT_EQ(eighty.work_pointer, "/winds/generator/count");
  job["flight_times_s"] = {50, 60, 70, 80, 90};
  job["winds"]["generator"]["count"] = 100000;
  expect_refused(job, 422, "job-too-large", "/winds/generator/count");
  // A coordinate the bands' models lack is the request's fault, at its entry (it was a 500).
  job = cost_example("wind_ensemble.json");
  job["coordinates"] = {"eta1", "eta7"};
  expect_refused(job, 422, "invalid-value", "/coordinates/1");
}

// The Mach box march is quadratic in the grid's boxes: 200 reduced frequencies on the largest
// grid allowed is refused at the frequencies; the example's estimate grows with them.
TEST(JobCost, LiftingSurfaceEstimateFollowsBoxesAndFrequencies) {
  json job = cost_example("lifting_surface.json");
  const JobEstimate small = estimate_job(job);
  job["boxes"] = 40;
  const JobEstimate finer = estimate_job(job);
  EXPECT_GT(finer.work, 8.0 * small.work);  // 4x the boxes, 16x the pairs (less the fixed part)
  json many = json::array();
  for (int i = 0; i < 200; ++i) many.push_back(0.01 * i);
  job["reduced_frequencies"] = many;
  job["boxes"] = 160;
  job["mach"] = 2.5;
  const JobEstimate big = estimate_job(job);
  EXPECT_EQ(big.work_pointer, "/reduced_frequencies");
  JobLimits limits;
  limits.max_work = 0.5 * big.work;
  expect_refused(job, 422, "job-too-large", "/reduced_frequencies", limits);
}

TEST(JobCost, ExtremeSectionAndDensityValuesAreInvalidValuesNotInternalErrors) {
  for (const char* key : {"mu", "sigma", "g"}) {
    json job = cost_example("flutter.json");
    job["model"]["typical_section"][key] = 1e308;
    expect_refused(job, 422, "schema-violation", std::string("/model/typical_section/") + key);
    EXPECT_EQ(problem_from([&] { estimate_job(job); }).pointer, std::string("/model/typical_section/") + key);
  }
  json job = cost_example("flutter_surface.json");
  job["density_kgpm3"] = 1e308;
  expect_refused(job, 422, "schema-violation", "/density_kgpm3");
  EXPECT_EQ(problem_from([&] { estimate_job(job); }).type, problem_type("invalid-value"));
}

// An inline vehicle whose band breaks a rule of the equations of motion (CR-326 I-7: a control
// law is sixth order; I-6: a compliant linkage needs an engine inertia) is refused at the field
// before the job is queued, by the band's own rules (vehicle::VehicleBand::validate), not met
// as an internal error when the model is assembled.
TEST(JobCost, InlineBandsBreakingTheModelsRulesAreRefusedAtTheField) {
  json job = cost_example("turbulence_response.json");
  job["vehicle"] = json::parse(*resource("api/catalog/vehicles/saturn-c5-like.json"));
  job["flight_times_s"] = json::array({job["vehicle"]["bands"][0]["flight_time_s"]});
  EXPECT_NO_THROW(validate_job(job, JobLimits{}));
  json no_sixth_order = job;
  no_sixth_order["vehicle"]["bands"][0]["control"]["abar"][6] = 0.0;
  expect_refused(no_sixth_order, 422, "invalid-value", "/vehicle/bands/0/control/abar/6");
  json compliant = job;
  compliant["vehicle"]["bands"][0]["engine"] = {{"compliance_stiffness_nm_per_rad", 1e6}};
  expect_refused(compliant, 422, "invalid-value", "/vehicle/bands/0/engine/inertia_kgm2");
}

TEST(JobCost, LimitsAreTheCallersAndNameTheField) {
  JobLimits tight;
  tight.max_work = 1.0;
  expect_refused(cost_example("flutter.json"), 422, "job-too-large", "/speed/count", tight);
  JobLimits small_results;
  small_results.max_result_bytes = 1000.0;
  const Problem p = refusal(cost_example("impulse_response.json"), small_results);
  EXPECT_EQ(p.pointer, "/output_dt_s");
  EXPECT_NE(p.detail.find("0.001 MB"), std::string::npos) << p.detail;
}

// 2^64 - 1 used to read as -1 in the schema validator and pass "maximum".
TEST(JobCost, TwoToTheSixtyFourMinusOneIsAboveEveryMaximum) {
  json job = cost_example("gust_sweep.json");
  job["wavelength_m"]["count"] = std::numeric_limits<std::uint64_t>::max();
  const Problem p = refusal(job);
  EXPECT_EQ(p.type, problem_type("schema-violation"));
  EXPECT_EQ(p.pointer, "/wavelength_m/count");
  EXPECT_NE(p.detail.find("18446744073709551615"), std::string::npos) << p.detail;  // the real value shown
  job["wavelength_m"]["count"] = std::uint64_t{1} << 63;
  EXPECT_EQ(refusal(job).pointer, "/wavelength_m/count");
}

}  // namespace
}  // namespace aeroresp::api
