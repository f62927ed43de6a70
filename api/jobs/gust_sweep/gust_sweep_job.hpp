#pragma once
// Job kind "gust_sweep": sinusoidal gust wavelength sweep of one bending mode
// (Lockheed N-3C-70-2 §4-5, docs/design.md §1.10), by the report's single-mode analysis or through
// the band's full coupled model.

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"

namespace aeroresp::api {

// `job` has passed schemas/gust_sweep.job.schema.json.
nlohmann::json run_gust_sweep_job(const nlohmann::json& job, JobContext& context);

// The same checks as run_gust_sweep_job, without sweeping; the work and result size it would take.
JobEstimate estimate_gust_sweep_job(const nlohmann::json& job);

}  // namespace aeroresp::api
