#pragma once
// Job kind "wind_ensemble" (CR-326 §VI recommendation 3): the wind_response
// analysis (paired envelope statistics and ratios, per band, representation and coordinate)
// over many wind profiles, with per-profile summaries in profile order and the distributions
// across the ensemble: percentiles of the maxima with distribution-free confidence bounds, and
// each ratio's mean, median, 5th/95th percentiles and a seeded bootstrap interval of the mean.
// docs/physics/ensembles.md.

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_setup.hpp"

namespace aeroresp::api {

// `job` has passed schemas/wind_ensemble.job.schema.json; it is read once (setup_wind_ensemble).
// A job with "shard": {"first", "count"} (the service's shard of a parent) returns the
// per-profile part of those profiles; one with "shard_results" (the parent, after its shards)
// aggregates them; any other runs whole.
nlohmann::json run_wind_ensemble_job(const nlohmann::json& job, JobContext& context);

// The same checks as the run (profiles, coverage, coordinates, kept ids), without responding;
// the work and result size, which grow with the profile count, and the profiles as the units
// the service may split the job into (JobEstimate::shard_units).
JobEstimate estimate_wind_ensemble_job(const nlohmann::json& job);
JobEstimate estimate_wind_ensemble(const WindEnsembleSetup& setup);

// The two halves, for a service that splits the profiles into shards: the per-profile
// summaries of profiles [first, first + count) ...
nlohmann::json run_wind_ensemble_profiles(const WindEnsembleSetup& setup, std::size_t first, std::size_t count,
                                          JobContext& context);
// ... and the result from the summaries of every profile, concatenated in profile order
// (the same numbers, bit for bit, however the profiles were split).
nlohmann::json aggregate_wind_ensemble(const WindEnsembleSetup& setup, const std::vector<nlohmann::json>& parts);

// The percentiles of per-profile maxima (NaN: missing) with distribution-free confidence bounds:
// {"count", "missing", "percentiles": [{"percent", "value", "lower", "upper", ...}]}.
nlohmann::json ensemble_percentiles_json(const std::vector<double>& values, const std::vector<double>& percents,
                                         double confidence);

}  // namespace aeroresp::api
