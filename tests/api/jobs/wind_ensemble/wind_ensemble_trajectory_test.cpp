// wind_ensemble with "dynamics": "trajectory": the design-load envelope along the vehicle
// against the per-profile trajectory_response maxima it is made of, its confidence bounds, the
// shards' aggregate against the whole run, the result's schema and the estimate's count.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "api/jobs/job_cost.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/jobs/wind_ensemble/ensemble_winds.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_job.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/schema_validation.hpp"
#include "tests/api/problem_testing.hpp"
#include "tests/support/memory_result_cache.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_of;

// A short flight through the high-q bands, five generated profiles.
json trajectory_ensemble_job(json extra = json::object()) {
  json j = {{"kind", "wind_ensemble"},
            {"vehicle", "saturn-c5-like"},
            {"dynamics", "trajectory"},
            {"flight_time_s", {{"from", 60}, {"to", 66}}},
            {"output_dt_s", 0.05},
            {"aero", {"II", "PWLG"}},
            {"reference", "PWLG"},
            {"coordinates", {"eta1", "q_alpha"}},
            {"winds", {{"generator", {{"model", "profile-1-like"}, {"count", 5}, {"seed", 4},
                                      {"vary", {{"peak_mps", {{"distribution", "uniform"}, {"min", 30}, {"max", 60}}}}}}}}},
            {"percentiles", {20, 50, 80, 99.865}},
            {"confidence", 0.9}};
  j.merge_patch(extra);
  if (extra.contains("winds")) j["winds"] = extra["winds"];
  return j;
}

// The named stations of the catalog vehicle saturn-c5-like.
const std::vector<std::string> kCatalogStations = {"flow_sensor",      "instrument_unit", "sii_sivb_interstage",
                                                   "sic_sii_interstage", "sic_lox_tank_aft", "sic_intertank",
                                                   "sic_thrust_structure"};

// The trajectory_response job of profile i of the ensemble's generator, with the moment at every
// named station besides the ensemble's coordinates.
json profile_trajectory_job(const json& ensemble, std::size_t i) {
  const EnsembleWinds winds(ensemble.at("winds"), "/winds");
  json coordinates = ensemble.at("coordinates");
  for (const auto& s : kCatalogStations) coordinates.push_back("bending_moment@" + s);
  return {{"kind", "trajectory_response"},
          {"vehicle", ensemble.at("vehicle")},
          {"wind", {{"model", winds.generated_model(i)}}},
          {"flight_time_s", ensemble.at("flight_time_s")},
          {"aero", ensemble.at("aero")},
          {"reference", ensemble.at("reference")},
          {"coordinates", std::move(coordinates)},
          {"coefficients", ensemble.value("coefficients", json("interpolated"))},
          {"output_dt_s", ensemble.at("output_dt_s")}};
}

// The sample p-quantile at rank p (n + 1), linear between neighbours, clamped to the extremes
// (Hyndman & Fan 1996, definition 6), written out here independently of core/statistics.
double rank_quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double h = p * static_cast<double>(v.size() + 1);
  if (h <= 1.0) return v.front();
  if (h >= static_cast<double>(v.size())) return v.back();
  const auto k = static_cast<std::size_t>(std::floor(h));
  return v[k - 1] + (h - static_cast<double>(k)) * (v[k] - v[k - 1]);
}

class WindEnsembleTrajectory : public ::testing::Test {
 protected:
  json run(const json& job) {
    JobContext context({}, &cache_);
    return run_job(job, context);
  }
  // observed_abs_max of every (representation, coordinate) of one trajectory_response result.
  static std::map<std::pair<std::string, std::string>, double> abs_maxima(const json& r) {
    std::map<std::pair<std::string, std::string>, double> m;
    for (const json& row : r.at("maxima").at("rows")) {
      m[{row.at("representation"), row.at("coordinate")}] = row.at("observed_abs_max").get<double>();
    }
    return m;
  }
  aeroresp::testing::MemoryResultCache cache_;
};

TEST_F(WindEnsembleTrajectory, EnvelopeIsThePercentileOfEachFlightsLargestAbsoluteMoment) {
  const json job = trajectory_ensemble_job();
  const json r = run(job);
  validate_against_schema(r, "schemas/wind_ensemble.result.schema.json");
  EXPECT_EQ(r.at("dynamics"), "trajectory");
  EXPECT_TRUE(r.at("bands").empty());
  // The per-profile flights, each run as its own trajectory_response job.
  std::vector<std::map<std::pair<std::string, std::string>, double>> flights;
  for (std::size_t i = 0; i < 5; ++i) flights.push_back(abs_maxima(run(profile_trajectory_job(job, i))));

  // Every named station of the catalog vehicle has a bending moment in the envelope, besides
  // q_alpha (a load indicator asked); eta1 (a model coordinate) is not enveloped.
  const std::vector<std::string>& stations = kCatalogStations;
  const json& rows = r.at("load_envelope").at("rows");
  ASSERT_EQ(rows.size(), (stations.size() + 1) * 2u * 4u);
  std::size_t checked = 0, bracketed = 0;
  for (const json& row : rows) {
    const std::string station = row.at("station");
    ASSERT_NE(station, "eta1");
    const std::string coordinate = station == "q_alpha" ? station : "bending_moment@" + station;
    if (station != "q_alpha") {
      ASSERT_NE(std::find(stations.begin(), stations.end(), station), stations.end()) << station;
      ASSERT_TRUE(row.at("x_m").is_number());
    } else {
      EXPECT_TRUE(row.at("x_m").is_null());
    }
    const std::string rep = row.at("representation");
    std::vector<double> v;
    for (const auto& f : flights) v.push_back(f.at({rep, coordinate}));
    // The ensemble's per-profile values are the flights' own, bit for bit.
    const json& per_profile = r.at("trajectory").at("coordinates").at(coordinate).at(rep).at("observed_abs_max");
    for (std::size_t i = 0; i < v.size(); ++i) ASSERT_EQ(per_profile.at(i).get<double>(), v[i]) << coordinate << " " << i;
    const double p = row.at("percentile").get<double>() / 100.0;
    const double direct = rank_quantile(v, p);
    EXPECT_NEAR(row.at("value").get<double>(), direct, 1e-12 * std::abs(direct)) << row.dump();
    // The bounds are order statistics of the values and bracket the estimate; at 99.865 % five
    // profiles give no upper bound (0.99865^5 > 0.05), and a warning says so.
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    for (const char* bound : {"ci_low", "ci_high"}) {
      if (row.at(bound).is_null()) continue;
      EXPECT_NE(std::find(sorted.begin(), sorted.end(), row.at(bound).get<double>()), sorted.end()) << row.dump();
    }
    if (row.at("ci_low").is_number()) {
      EXPECT_LE(row.at("ci_low").get<double>(), row.at("value").get<double>());
    }
    if (row.at("ci_high").is_number()) {
      EXPECT_GE(row.at("ci_high").get<double>(), row.at("value").get<double>());
    }
    if (row.at("ci_low").is_number() && row.at("ci_high").is_number()) ++bracketed;
    if (p > 0.99) {
      EXPECT_TRUE(row.at("ci_high").is_null()) << row.dump();
    }
    EXPECT_EQ(row.size(), 7u) << "exactly station, x_m, representation, percentile, value, ci_low, ci_high";
    ++checked;
  }
  EXPECT_EQ(checked, rows.size());
  EXPECT_GT(bracketed, 0u) << "the median of five profiles has a 90 % interval (x_(1), x_(5)): coverage 1 - 2/32";
  bool warned = false;
  for (const json& w : r.at("warnings")) warned = warned || w.at("code") == "envelope-bound-missing";
  EXPECT_TRUE(warned);
  // The moment is not the same at every station: the envelope is a shape along the vehicle.
  double lowest = INFINITY, highest = 0.0;
  for (const json& row : rows) {
    if (row.at("station") == "q_alpha" || row.at("percentile") != 50 || row.at("representation") != "PWLG") continue;
    lowest = std::min(lowest, row.at("value").get<double>());
    highest = std::max(highest, row.at("value").get<double>());
  }
  EXPECT_GT(highest, 2.0 * lowest);
}

TEST_F(WindEnsembleTrajectory, OneProfileEnvelopeIsTheTrajectorysObservedAbsMax) {
  const json job = trajectory_ensemble_job({{"winds", {{"generator", {{"model", "profile-1-like"}, {"count", 1}, {"seed", 9}}}}},
                                            {"coefficients", {{"frozen_at_s", 60}}}});
  const json r = run(job);
  validate_against_schema(r, "schemas/wind_ensemble.result.schema.json");
  const auto flight = abs_maxima(run(profile_trajectory_job(job, 0)));
  std::size_t compared = 0;
  for (const json& row : r.at("load_envelope").at("rows")) {
    const std::string station = row.at("station");
    const std::string coordinate = station == "q_alpha" ? station : "bending_moment@" + station;
    // One value: every percentile is that value.
    EXPECT_EQ(row.at("value").get<double>(), flight.at({row.at("representation"), coordinate})) << row.dump();
    ++compared;
  }
  EXPECT_EQ(compared, 8u * 2u * 4u);
  EXPECT_EQ(r.at("trajectory").at("coefficients"), json({{"frozen_at_s", 60}}));
}

TEST_F(WindEnsembleTrajectory, ShardsAggregateToTheWholeRunBitForBit) {
  const json job = trajectory_ensemble_job();
  json whole = run(job);
  const std::vector<json> shards = shard_jobs(job, estimate_job(job).shard_units, 2);
  ASSERT_EQ(shards.size(), 3u);  // 2 + 2 + 1 profiles
  json parts = json::array();
  // In reverse order, each through its text as the store keeps it.
  for (auto it = shards.rbegin(); it != shards.rend(); ++it) parts.push_back(json::parse(run(*it).dump()));
  json parent = job;
  parent["shard_results"] = parts;
  json sharded = run(parent);
  whole.erase("cache");
  sharded.erase("cache");
  EXPECT_EQ(sharded.dump(), whole.dump());
}

TEST_F(WindEnsembleTrajectory, RefusalsNameTheField) {
  const auto pointer_of = [](const json& job) {
    try {
      (void)validate_job(job, JobLimits{});
    } catch (const ProblemError& e) {
      return e.problem().pointer;
    }
    return std::string("accepted");
  };
  EXPECT_EQ(pointer_of(trajectory_ensemble_job()), "accepted");
  EXPECT_EQ(pointer_of(trajectory_ensemble_job({{"flight_times_s", {70}}})), "/flight_times_s");
  EXPECT_EQ(pointer_of(trajectory_ensemble_job({{"keep_histories", {"seed-4"}}})), "/keep_histories");
  EXPECT_EQ(pointer_of(trajectory_ensemble_job({{"flight_time_s", {{"from", 60}, {"to", 500}}}})), "/flight_time_s/to");
  EXPECT_EQ(pointer_of(trajectory_ensemble_job({{"coefficients", {{"frozen_at_s", 61}}}})), "/coefficients/frozen_at_s");
  json bands = trajectory_ensemble_job();
  bands.erase("dynamics");
  bands["flight_times_s"] = {70};
  EXPECT_EQ(pointer_of(bands), "/flight_time_s");
}

TEST_F(WindEnsembleTrajectory, EstimateCountsEveryProfilesFlight) {
  const auto work = [](int count, double to) {
    return estimate_job(trajectory_ensemble_job(
                            {{"winds", {{"generator", {{"model", "profile-1-like"}, {"count", count}, {"seed", 1}}}}},
                             {"flight_time_s", {{"from", 60}, {"to", to}}}}))
        .work;
  };
  // Linear in the profiles and in the flight's duration, beyond the growth tables' share.
  EXPECT_NEAR(work(40, 66) / work(10, 66), 4.0, 0.05);
  EXPECT_GT(work(10, 80) / work(10, 66), 1.5);
  const JobEstimate e = estimate_job(trajectory_ensemble_job());
  EXPECT_EQ(e.work_pointer, "/winds/generator/count");
  EXPECT_GT(e.result_bytes, 5.0 * 2.0 * 10.0 * 3.0 * 10.0);
}

}  // namespace
}  // namespace aeroresp::api
