#pragma once
// Job kind "wind_response": responses to a wind profile over each band's altitude window, their
// extreme-excursion statistics and the representations' ratio tables (CR-326 §III.D, §IV,
// Tables II-IV; Figs. 25-35, 42-99).

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"

namespace aeroresp::api {

// `job` has passed schemas/wind_response.job.schema.json.
nlohmann::json run_wind_response_job(const nlohmann::json& job, JobContext& context);

// The same checks as run_wind_response_job, without convolving; the work and result size.
JobEstimate estimate_wind_response_job(const nlohmann::json& job);

}  // namespace aeroresp::api
