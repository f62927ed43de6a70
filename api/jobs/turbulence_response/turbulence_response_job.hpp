#pragma once
// Job kind "turbulence_response": each band's responses to continuous lateral
// turbulence (von Karman or Dryden, frozen at the band velocity) with penetration and lift
// growth exact, for every representation: H(f), PSDs, rms, zero-crossing rates, Rice's
// exceedance, the level exceeded with a probability in a duration, ratios against the
// reference representation, the adequacy-of-immersion table and the two-way check of H.
// docs/physics/turbulence.md.

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"

namespace aeroresp::api {

// `job` has passed schemas/turbulence_response.job.schema.json.
nlohmann::json run_turbulence_response_job(const nlohmann::json& job, JobContext& context);

// The same checks as run_turbulence_response_job, without responding; the work and result size.
JobEstimate estimate_turbulence_response_job(const nlohmann::json& job);

}  // namespace aeroresp::api
