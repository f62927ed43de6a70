#pragma once
// Job kind "growth_functions": the generalized wind forces N, M, Q_m of a band for a unit step
// or impulse wind and the requested representations (CR-326 Figs. 1-6).

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"

namespace aeroresp::api {

// `job` has passed schemas/growth_functions.job.schema.json.
nlohmann::json run_growth_functions_job(const nlohmann::json& job, JobContext& context);

// The same checks as run_growth_functions_job, without computing; the work and result size.
JobEstimate estimate_growth_functions_job(const nlohmann::json& job);

}  // namespace aeroresp::api
