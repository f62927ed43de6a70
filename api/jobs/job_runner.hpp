#pragma once
// Runs one job description {"kind": ...} to its result: the same path for the HTTP service and
// the offline CLI (docs/design.md §3).

#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/jobs/job_context.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/validation/problem.hpp"

namespace aeroresp::api {

// Parses job text with api::read_json (UTF-8, nesting and value limits). Throws ProblemError 400
// "malformed-json" with the byte position of the error, "json-too-deep", "json-too-many-values".
nlohmann::json parse_job_text(std::string_view text);

// Validates a job request as the server does before it queues it: the envelope
// (schemas/job.schema.json), a known kind (422 "unknown-kind"), then the kind's schema. Returns
// the kind. Throws ProblemError.
const JobKind& validate_job_request(const nlohmann::json& job);

// Validates `job` against schemas/job.schema.json, then against the schema of its kind, and runs
// the kind's handler. Every failure is a ProblemError: 422 "schema-violation" / "unknown-kind"
// for the envelope, whatever the handler raises (e.g. 404 "unknown-vehicle"), and 500
// "internal" for any other exception, its message kept in the detail.
// The result carries "cache": {"hits", "misses"} from the context's cache usage. JobCancelled
// (from context.progress) passes through.
nlohmann::json run_job(const nlohmann::json& job, JobContext& context);

// The compact text of a finished result, as it is stored and served, checked where it is built
// (the worker, the CLI): a number that is not finite (an overflow the input's ranges did not
// prevent) is 422 "non-finite-result" naming the result's member, never a silent null; a text
// longer than `max_result_bytes` (--max-result-mb; <= 0: no limit) is 422 "result-too-large"
// and is never stored.
std::string checked_result_text(const nlohmann::json& result, double max_result_bytes);
// The first check of checked_result_text alone, for a result kept as a tree (the in-thread
// workers of the server's unit tests): 422 "non-finite-result" naming the member.
void require_finite_result(const nlohmann::json& result);

// The shard requests of a job of `units` units (JobEstimate::shard_units) for at most
// `per_shard` units each: the job plus "shard": {"first", "count"}, in order; empty when it
// does not split (units <= per_shard, or per_shard 0).
std::vector<nlohmann::json> shard_jobs(const nlohmann::json& job, std::size_t units, std::size_t per_shard);

// Without a progress sink or cache (the CLI without --cache, tests).
nlohmann::json run_job(const nlohmann::json& job);

// run_job for a user's job that validate_job_request (or validate_job) has accepted as `kind`:
// the same result without checking the job against its schemas a second time (the CLI checks
// it as POST /v1/jobs does, then runs it).
nlohmann::json run_validated_job(const JobKind& kind, const nlohmann::json& job, JobContext& context);

// The reference of an internal error's message: 8 hex digits, the same for the same message.
std::string internal_error_reference(std::string_view message);
// Logs `message` to stderr with its reference and returns the 500 "internal" problem whose
// detail names the reference, not the message (no library text reaches a client).
Problem internal_error_problem(std::string_view message);
// Throws internal_error_problem(message) as a ProblemError.
[[noreturn]] void throw_internal_error(std::string_view message);

// Calls `handler(job, context)`; ProblemError and JobCancelled pass through, any other exception
// becomes 500 "internal" with its message as the detail.
nlohmann::json run_handler(JobHandler handler, const nlohmann::json& job, JobContext& context);

// The kinds run_job knows, in the registry's order (api/jobs/job_kinds.hpp).
std::vector<std::string_view> job_kinds();

}  // namespace aeroresp::api
