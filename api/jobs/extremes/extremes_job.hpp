#pragma once
// Job kind "extremes": extreme-excursion statistics of responses in one band window, from
// points chosen by the user or from sampled responses (automatic envelope selection), and the
// ratio table to a reference representation (CR-326 §IV, Tables III-IV; docs/design.md §1.8-1.9).

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_cost.hpp"

namespace aeroresp::api {

// `job` has passed schemas/extremes.job.schema.json. Semantic problems (too few points,
// altitudes that do not increase, types that cannot be inferred or do not alternate, a
// reference that is not among the sets) are ProblemError 422 "invalid-value" pointing at the
// field.
nlohmann::json run_extremes_job(const nlohmann::json& job, JobContext& context);

// An extremes job is its own validation: its work is linear in the samples and points it carries
// (bounded by the body size), so the estimate runs it and keeps only the result's size.
JobEstimate estimate_extremes_job(const nlohmann::json& job);

}  // namespace aeroresp::api
