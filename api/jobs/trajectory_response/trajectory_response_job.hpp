#pragma once
// The trajectory_response job: a vehicle flying through a wind with its coefficients
// interpolated along the flight (or frozen at one band), the state advanced by a time-varying
// integrator (core/response/trajectory_response.hpp, docs/physics/trajectory.md).

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"
#include "core/response/trajectory_response.hpp"

namespace aeroresp::api {

nlohmann::json run_trajectory_response_job(const nlohmann::json& job, JobContext& context);
JobEstimate estimate_trajectory_response_job(const nlohmann::json& job);

// The flight job["flight_time_s"] {from, to}, job["output_dt_s"] (0.05 s) and, for
// job["coefficients"] {frozen_at_s}, the band its coefficients are frozen at: trajectory_response's
// and the trajectory ensemble's flight, unchecked (response::trajectory_size checks it).
response::TrajectorySettings read_trajectory_settings(const nlohmann::json& job);

// The band of the earliest flight time (where a flight's state and growth functions start).
const vehicle::VehicleBand& earliest_band(const vehicle::Vehicle& vehicle);

// 422 at /flight_time_s/from or /to unless the flight starts within the vehicle's bands and ends
// by its last one (the coefficients are interpolated, never extrapolated).
void check_flight_within_bands(const vehicle::Vehicle& vehicle, const response::TrajectorySettings& settings);

// The work (~microseconds) of one flight of `representations` representations through a wind:
// what estimate_trajectory_response_job counts per flight, and wind_ensemble per profile.
double trajectory_flight_work(const vehicle::Vehicle& vehicle, const response::TrajectorySettings& settings,
                              std::size_t representations);

}  // namespace aeroresp::api
