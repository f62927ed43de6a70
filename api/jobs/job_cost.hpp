#pragma once
// What a job will cost, known before it is queued. Each kind's estimator
// reads the request as its handler will (the same parsing and the same core validate() calls,
// so every range check of the core runs at submission) and counts the work, the peak memory and
// the size of the result from its sizes: samples x steps, speeds x Mach numbers x modes,
// wavelengths x samples, body segments, shape stations, lumps, Mach boxes, refinement, ... It
// runs in the server process, outside every worker limit, so it never generates or solves what
// it estimates (a spectral wind, an envelope selection): its time and memory are bounded by the
// document's size whatever its values, and what needs generating to be checked is checked by
// the worker (docs/reliability.md, "Admission").
//
// Work is in units of about one microsecond of one core of the CI machine (2-core x86-64), from
// per-kind constants calibrated on the examples (docs/reliability.md, "Job cost"); the result
// size in bytes of the compact result JSON. Both are estimates to within a small factor: they
// are meant to refuse what is orders of magnitude too large, not to schedule.

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

struct JobEstimate {
  double work = 0.0;          // ~microseconds
  double result_bytes = 0.0;  // compact JSON
  // Peak memory the job adds to its process (the arrays it keeps at once, the result's JSON tree
  // and its text); an upper bound within the factor docs/reliability.md states per kind.
  double memory_bytes = 0.0;
  // The fields that make the job large: what a client has to change (e.g. "/speed/count").
  std::string work_pointer;
  std::string size_pointer;
  std::string memory_pointer;  // empty: the size_pointer's
  // A kind whose work splits (wind_ensemble: its profiles) gives the number of units the service
  // may divide among shard jobs (shard_jobs, api/jobs/job_runner.hpp); 0: the job never splits.
  std::size_t shard_units = 0;
};

// Every estimator's sizes come from the document alone (counts, spans and steps), never from
// running what it estimates: computing one takes microseconds and kilobytes whatever the values.
// A parsed result JSON tree takes about this many bytes per byte of its compact text (a
// nlohmann::json value is 16 bytes and an array of doubles holds one per ~20 characters), and
// the text is built from the tree while the tree is alive.
constexpr double kResultTreeBytesPerTextByte = 3.0;
// The memory of the result a kind builds: its tree and its text at once.
inline double result_memory_bytes(double result_bytes) { return result_bytes * (kResultTreeBytesPerTextByte + 1.0); }

struct JobLimits {
  // Defaults (server --max-job-cost, --max-result-mb; the CLI's options of the same names) admit
  // every example and benchmark job with a wide margin (the largest example costs about 2e6,
  // the largest result is 9 MB) and refuse runaway requests (docs/security.md).
  double max_work = 6.0e8;          // ~10 minutes of one core
  double max_result_bytes = 64.0e6;  // 64 MB
  // --job-memory-mb: the address space a job may add to its worker; 0 or less: no limit.
  double max_memory_bytes = 4096.0 * 1048576.0;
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

struct JobKind;
// The same check, returning the job's kind (for run_validated_job) and setting `estimate`.
const JobKind& validate_job(const nlohmann::json& job, const JobLimits& limits, JobEstimate& estimate);

}  // namespace aeroresp::api
