#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "api/jobs/job_cost.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/jobs/wind_ensemble/ensemble_winds.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_job.hpp"
#include "api/validation/problem.hpp"
#include "api/validation/schema_validation.hpp"
#include "api/inputs/wind_json.hpp"
#include "tests/api/problem_testing.hpp"
#include "tests/support/memory_result_cache.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;
using testing::problem_of;

json ensemble_job(json extra = json::object()) {
  json j = {{"kind", "wind_ensemble"},
            {"vehicle", "saturn-c5-like"},
            {"flight_times_s", {70, 80}},
            {"aero", {"II", "PP", "PWLG"}},
            {"reference", "PWLG"},
            {"coordinates", {"eta1", "xi1"}},
            {"winds", {{"generator", {{"model", "profile-1-like"}, {"count", 6}, {"seed", 1}}}}},
            {"percentiles", {50, 95}},
            {"confidence", 0.9},
            {"bootstrap", {{"resamples", 200}, {"seed", 3}}}};
  j.merge_patch(extra);
  if (extra.contains("winds")) j["winds"] = extra["winds"];  // replaced, not merged
  return j;
}

class WindEnsembleJob : public ::testing::Test {
 protected:
  json run(const json& job) {
    JobContext context({}, &cache_);
    return run_job(job, context);
  }
  aeroresp::testing::MemoryResultCache cache_;
};

TEST_F(WindEnsembleJob, SummariesInProfileOrderAndDistributions) {
  const json r = run(ensemble_job({{"keep_histories", {"seed-3"}}}));
  validate_against_schema(r, "schemas/wind_ensemble.result.schema.json");
  EXPECT_EQ(r["profiles"]["count"], 6);
  EXPECT_EQ(r["profiles"]["ids"][0], "seed-1");
  EXPECT_EQ(r["profiles"]["ids"][5], "seed-6");
  ASSERT_EQ(r["bands"].size(), 2u);
  const auto& ii = r["bands"][0]["coordinates"]["eta1"]["II"];
  EXPECT_EQ(ii["observed_max"].size(), 6u);
  EXPECT_EQ(ii["observed_max_ratio"].size(), 6u);
  const auto& d = ii["ratios"]["observed_max_ratio"];
  ASSERT_FALSE(d["mean"].is_null()) << d.dump();
  EXPECT_LE(d["ci"][0].get<double>(), d["mean"].get<double>());
  EXPECT_GE(d["ci"][1].get<double>(), d["mean"].get<double>());
  EXPECT_NEAR(d["mean"].get<double>(), 1.0, 0.1);
  // The reference has maxima but no ratio arrays.
  EXPECT_FALSE(r["bands"][0]["coordinates"]["eta1"]["PWLG"].contains("ratios"));
  // Percentiles of the maxima: 6 values give the median's interval at 90 % but not the 95th's
  // upper bound (0.95^6 = 0.74 > 0.05).
  const auto& pcts = ii["maxima"]["observed_max"]["percentiles"];
  ASSERT_EQ(pcts.size(), 2u);
  EXPECT_FALSE(pcts[0]["lower"].is_null());
  EXPECT_TRUE(pcts[1]["upper"].is_null());
  EXPECT_TRUE(pcts[1].contains("reason"));
  // The summary in words: 2 bands x 2 coordinates x 2 representations x 3 ratios.
  ASSERT_EQ(r["summary"].size(), 2u * 2u * 2u * 3u);
  const std::string text = r["summary"][0]["text"];
  EXPECT_NE(text.find("/PWLG"), std::string::npos) << text;
  EXPECT_NE(text.find("% (90 % CI "), std::string::npos) << text;
  // Only the profile named keeps its histories.
  ASSERT_EQ(r["histories"].size(), 1u);
  EXPECT_EQ(r["histories"][0]["id"], "seed-3");
  EXPECT_EQ(r["histories"][0]["bands"][0]["responses"]["II"]["eta1"].size(),
            r["histories"][0]["bands"][0]["altitude_m"].size());
}

// Each profile's numbers are those of wind_response on the same wind (the shared transforms
// change nothing but rounding).
TEST_F(WindEnsembleJob, EachProfileIsTheWindResponseOfItsWind) {
  const json job = ensemble_job();
  const json r = run(job);
  const EnsembleWinds winds(job["winds"], "/winds");
  for (std::size_t i : {0u, 4u}) {
    const json single = run({{"kind", "wind_response"}, {"vehicle", "saturn-c5-like"}, {"flight_times_s", {70, 80}},
                             {"coordinates", {"eta1", "xi1"}}, {"include_responses", false},
                             {"wind", {{"model", winds.generated_model(i)}}}});
    for (std::size_t b = 0; b < 2; ++b) {
      for (const char* c : {"eta1", "xi1"}) {
        for (const char* rep : {"II", "PP", "PWLG"}) {
          const auto& e = single["bands"][b]["extremes"][rep][c];
          const auto& en = r["bands"][b]["coordinates"][c][rep];
          EXPECT_EQ(e["matched_points"], en["matched_points"][i]);
          EXPECT_NEAR(e["observed_max"].get<double>(), en["observed_max"][i].get<double>(),
                      1e-10 * std::abs(e["observed_max"].get<double>()));
        }
      }
    }
  }
}

// Split into parts in any way, the aggregate is the same bit for bit (summaries merged in
// profile order, bootstrap seeded per statistic).
TEST_F(WindEnsembleJob, AggregateDoesNotDependOnHowProfilesAreSplit) {
  const WindEnsembleSetup job = setup_wind_ensemble(ensemble_job());
  JobContext context({}, &cache_);
  const json whole = aggregate_wind_ensemble(job, {run_wind_ensemble_profiles(job, 0, 6, context)});
  const json split = aggregate_wind_ensemble(
      job, {run_wind_ensemble_profiles(job, 4, 2, context), run_wind_ensemble_profiles(job, 0, 1, context),
            run_wind_ensemble_profiles(job, 1, 3, context)});
  json a = whole, b = split;
  a.erase("cache");
  b.erase("cache");
  EXPECT_EQ(a.dump(), b.dump());
  // Through text, as a service stores the parts: still the same.
  const json through_text = aggregate_wind_ensemble(
      job, {json::parse(run_wind_ensemble_profiles(job, 0, 3, context).dump()),
            json::parse(run_wind_ensemble_profiles(job, 3, 3, context).dump())});
  json c = through_text;
  c.erase("cache");
  EXPECT_EQ(a.dump(), c.dump());
}

TEST_F(WindEnsembleJob, VaryDrawsWithinItsRangesDeterministically) {
  const json winds = {{"generator",
                       {{"count", 20},
                        {"seed", 100},
                        {"vary",
                         {{"peak_mps", {{"distribution", "uniform"}, {"min", 30.0}, {"max", 60.0}}},
                          {"rms_mps", {{"distribution", "normal"}, {"mean", 3.0}, {"sd", 0.5}, {"min", 2.0}, {"max", 4.0}}},
                          {"peak_altitude_m", {{"distribution", "uniform"}, {"min", 11000.0}, {"max", 14000.0}}}}}}}};
  const EnsembleWinds a(winds, "/winds"), b(winds, "/winds");
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < 20; ++i) {
    const json m = a.generated_model(i);
    EXPECT_EQ(m, b.generated_model(i));
    EXPECT_EQ(m["seed"], 100 + i);
    const double peak = m["peak_mps"].get<double>();
    EXPECT_GE(peak, 30.0);
    EXPECT_LE(peak, 60.0);
    lo = std::min(lo, peak);
    hi = std::max(hi, peak);
    EXPECT_GE(m["rms_mps"].get<double>(), 2.0);
    EXPECT_LE(m["rms_mps"].get<double>(), 4.0);
    EXPECT_EQ(std::fmod(m["peak_altitude_m"].get<double>() - 2350.0, 25.0), 0.0);  // on the grid
    const auto profile = a.profile(i);
    // The model puts the requested peak where it was asked.
    double best = -1e9, at = 0.0;
    for (std::size_t k = 0; k < profile->altitudes_m().size(); ++k) {
      if (profile->winds_mps()[k] > best) {
        best = profile->winds_mps()[k];
        at = profile->altitudes_m()[k];
      }
    }
    EXPECT_NEAR(best, peak, 1e-9);
    EXPECT_EQ(at, m["peak_altitude_m"].get<double>());
  }
  EXPECT_GT(hi - lo, 10.0);  // they do vary
}

TEST_F(WindEnsembleJob, CsvProfileSetAndListsNameTheirProfiles) {
  // Two profiles in one CSV: the catalog profiles' tables.
  std::string csv = "profile,altitude_m,wind_mps\n";
  for (const char* name : {"profile-1-like", "profile-2-like"}) {
    const auto p = catalog_wind(name);
    for (std::size_t k = 0; k < p->altitudes_m().size(); ++k) {
      csv += std::string(name) + "," + json(p->altitudes_m()[k]).dump() + "," + json(p->winds_mps()[k]).dump() + "\n";
    }
  }
  const json from_csv = run(ensemble_job({{"winds", {{"csv", csv}}}, {"flight_times_s", {70}}}));
  const json from_list = run(ensemble_job({{"winds", {{"profiles", {"profile-1-like", "profile-2-like"}}}},
                                           {"flight_times_s", {70}}}));
  EXPECT_EQ(from_csv["profiles"]["ids"], json({"profile-1-like", "profile-2-like"}));
  EXPECT_EQ(from_csv["profiles"]["source"], "csv");
  EXPECT_EQ(from_csv["bands"][0]["coordinates"]["eta1"]["II"]["observed_max"],
            from_list["bands"][0]["coordinates"]["eta1"]["II"]["observed_max"]);
}

TEST_F(WindEnsembleJob, BadInputNamesTheProfile) {
  auto p = problem_of(ensemble_job({{"winds", {{"profiles", {"profile-1-like", {{"altitude_m", {9000, 9100}}, {"wind_mps", {1, 2}}}}}}}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/winds/profiles/1");
  p = problem_of(ensemble_job({{"winds", {{"csv", "profile,altitude_m,wind_mps\na,9000,1\na,8900,2\n"}}}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/winds/csv");
  EXPECT_NE(p.detail.find("line 3"), std::string::npos) << p.detail;
  p = problem_of(ensemble_job({{"winds", {{"csv", "altitude_m,wind_mps\n9000,1\n"}}}}));
  EXPECT_EQ(p.pointer, "/winds/csv");
  p = problem_of(ensemble_job({{"keep_histories", {"seed-99"}}}));
  EXPECT_EQ(p.pointer, "/keep_histories/0");
  p = problem_of(ensemble_job({{"reference", "II"}, {"aero", {"PP", "PWLG"}}}));
  EXPECT_EQ(p.pointer, "/reference");
  p = problem_of(ensemble_job({{"winds", {{"generator", {{"count", 2}, {"model", "no-such-wind"}}}}}}));
  EXPECT_EQ(p.status, 404);
}

// A listed profile with an unsuffixed altitude and no unit is refused at that profile's unit,
// not read as metres.
TEST_F(WindEnsembleJob, AListedProfileWithoutItsUnitIsRefusedAtTheUnit) {
  const json in_feet = {{"altitude", {28000, 30000, 32000, 34000, 36000, 38000, 40000, 42000, 44000, 46000}},
                        {"wind_mps", {10, 12, 14, 16, 18, 20, 22, 24, 26, 28}}};
  auto p = problem_of(ensemble_job({{"winds", {{"profiles", {"profile-1-like", in_feet}}}}}));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.pointer, "/winds/profiles/1/altitude_unit");
  EXPECT_NE(p.detail.find("'altitude_unit' is required with 'altitude'"), std::string::npos) << p.detail;
}

// The shard requests the service makes, run through run_job as a worker runs
// them, give the unsplit result; a user cannot send the service's own members.
TEST_F(WindEnsembleJob, ShardRequestsRunThroughRunJobGiveTheWholeResult) {
  const json job = ensemble_job();
  const JobEstimate estimate = estimate_job(job);
  EXPECT_EQ(estimate.shard_units, 6u);  // the profiles
  EXPECT_TRUE(shard_jobs(job, estimate.shard_units, 6).empty());  // not more than a shard: run whole
  EXPECT_TRUE(shard_jobs(job, estimate.shard_units, 0).empty());  // the service never splits
  const auto shards = shard_jobs(job, estimate.shard_units, 4);
  ASSERT_EQ(shards.size(), 2u);
  EXPECT_EQ(shards[1].at("shard"), json({{"first", 4}, {"count", 2}}));
  json parent = job;
  parent["shard_results"] = json::array();
  for (const auto& shard : shards) parent["shard_results"].push_back(json::parse(run(shard).dump()));
  json a = run(parent), b = run(job);
  a.erase("cache");
  b.erase("cache");
  EXPECT_EQ(a.dump(), b.dump());
  json sent = job;
  sent["shard"] = {{"first", 0}, {"count", 1}};
  try {
    validate_job(sent, {});
    ADD_FAILURE() << "a user's \"shard\" was admitted";
  } catch (const ProblemError& e) {
    EXPECT_EQ(e.problem().status, 422);
  }
}

}  // namespace
}  // namespace aeroresp::api
