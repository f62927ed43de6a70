#pragma once
// wind_ensemble with "dynamics": "trajectory": every profile flown through the trajectory
// (core/response/trajectory_response.hpp, coefficients interpolated along the flight or frozen
// at one band) instead of through frozen bands, and the design-load envelope along the vehicle:
// per load indicator (the bending moment at every named station and any other load indicator
// asked) and representation, the percentiles over the profiles of each flight's largest |y|,
// with distribution-free confidence bounds (docs/physics/ensembles.md, "Design-load envelopes").
//
// The same halves as a band ensemble (wind_ensemble_job.hpp): the per-profile maxima of a
// range of profiles, and the aggregate from every profile's, concatenated in profile order; the
// numbers are the same bit for bit however the profiles are split into shards.

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"
#include "api/jobs/wind_ensemble/wind_ensemble_setup.hpp"

namespace aeroresp::api {

bool is_trajectory_ensemble(const nlohmann::json& job);

// The trajectory's plan of the job (its part of setup_wind_ensemble).
EnvelopePlan make_envelope_plan(const nlohmann::json& job);
// Every profile must cover the altitudes flown: 422 naming the first that does not.
void check_flight_coverage(const EnsembleWinds& winds, const EnvelopePlan& plan);

// `setup.trajectory` is set.
nlohmann::json run_trajectory_ensemble_profiles(const WindEnsembleSetup& setup, std::size_t first, std::size_t count,
                                                JobContext& context);
nlohmann::json aggregate_trajectory_ensemble(const WindEnsembleSetup& setup, const std::vector<nlohmann::json>& parts);
JobEstimate estimate_trajectory_ensemble(const WindEnsembleSetup& setup);

}  // namespace aeroresp::api
