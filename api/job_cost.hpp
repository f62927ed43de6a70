#pragma once
// What a job will cost, known before it is queued. Each kind's estimator
// reads the request as its handler will (the same parsing and the same core validate() calls,
// so every range check of the core runs at submission) and counts the work and the size of the
// result from it: samples x steps, speeds x Mach numbers x modes, wavelengths x samples, ...
//
// Work is in units of about one microsecond of one core of the CI machine (2-core x86-64), from
// per-kind constants calibrated on the examples (docs/reliability.md, "Job cost"); the result
// size in bytes of the compact result JSON. Both are estimates to within a small factor: they
// are meant to refuse what is orders of magnitude too large, not to schedule.

#include <string>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

struct JobEstimate {
  double work = 0.0;          // ~microseconds
  double result_bytes = 0.0;  // compact JSON
  // The fields that make the job large: what a client has to change (e.g. "/speed/count").
  std::string work_pointer;
  std::string size_pointer;
};

struct JobLimits {
  // Defaults (server --max-job-cost, --max-result-mb; the CLI's options of the same names) admit
  // every example and benchmark job with a wide margin (the largest example costs about 2e6,
  // the largest result is 9 MB) and refuse runaway requests (docs/security.md).
  double max_work = 6.0e8;          // ~10 minutes of one core
  double max_result_bytes = 64.0e6;  // 64 MB
};

// The schema-valid `job`'s estimate, by kind. Bad values are ProblemError 422 "invalid-value"
// (or 404 for unknown catalog names) at their pointers, exactly as running the job would raise.
JobEstimate estimate_job(const nlohmann::json& job);

// Throws ProblemError 422 "job-too-large" naming the field that makes the job large and the
// limit when `estimate` exceeds `limits`.
void check_job_limits(const JobEstimate& estimate, const JobLimits& limits);

// The whole submission-time check: the envelope and kind schemas, every range check of the
// kind (estimate_job) and the limits. What POST /v1/jobs and `aeroresp run` do before running.
JobEstimate validate_job(const nlohmann::json& job, const JobLimits& limits);

}  // namespace aeroresp::api
