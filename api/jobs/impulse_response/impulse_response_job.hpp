#pragma once
// Job kind "impulse_response": impulsive or indicial responses of every coordinate of a band
// for the requested representations (CR-326 §III.C, Figs. 7-24, App. III).

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"

namespace aeroresp::api {

// `job` has passed schemas/impulse_response.job.schema.json.
nlohmann::json run_impulse_response_job(const nlohmann::json& job, JobContext& context);

// The same checks as run_impulse_response_job, without integrating; the work and result size.
JobEstimate estimate_impulse_response_job(const nlohmann::json& job);

}  // namespace aeroresp::api
