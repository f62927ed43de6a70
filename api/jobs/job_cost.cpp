#include "api/jobs/job_cost.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "api/inputs/field_reader.hpp"
#include "api/jobs/job_kinds.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem_types.hpp"
#include "api/validation/schema_validation.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

std::string shown(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

// The problem the run would raise is raised here: ProblemError as it is, a core ParameterError
// at its path, any other exception as the job's own failure would be (500 "internal").
template <typename Estimate>
JobEstimate guarded(Estimate&& estimate, const json& job) {
  try {
    return estimate(job);
  } catch (const ProblemError&) {
    throw;
  } catch (const ParameterError& e) {
    rethrow_parameter_error(e, "");
  }
}

}  // namespace

JobEstimate estimate_job(const json& job) {
  const std::string kind = job.at("kind").get<std::string>();
  const JobKind* found = find_job_kind(kind);
  if (found != nullptr && found->estimate != nullptr) {
    JobEstimate estimate = guarded(found->estimate, job);
    // Every job holds its request and builds its result: at least their memory. A non-finite
    // figure (an overflowed product of sizes) is an estimate beyond every limit.
    estimate.memory_bytes += result_memory_bytes(estimate.result_bytes) + 4.0 * static_cast<double>(job.dump().size());
    for (double* x : {&estimate.work, &estimate.result_bytes, &estimate.memory_bytes}) {
      if (!std::isfinite(*x)) *x = std::numeric_limits<double>::infinity();
    }
    return estimate;
  }
  return JobEstimate{};
}

void check_job_limits(const JobEstimate& estimate, const JobLimits& limits) {
  if (!(estimate.work <= limits.max_work)) {
    throw_problem("job-too-large",
                  "the job would take about " + shown(estimate.work) + " work units (~microseconds of one core); the "
                  "limit (--max-job-cost) is " + shown(limits.max_work) + ": reduce the field at the pointer",
                  estimate.work_pointer);
  }
  if (!(estimate.result_bytes <= limits.max_result_bytes)) {
    throw_problem("job-too-large",
                  "the result would be about " + shown(estimate.result_bytes / 1e6) + " MB; the limit (--max-result-mb) "
                  "is " + shown(limits.max_result_bytes / 1e6) + " MB: reduce the field at the pointer",
                  estimate.size_pointer);
  }
  if (limits.max_memory_bytes > 0.0 && !(estimate.memory_bytes <= limits.max_memory_bytes)) {
    throw_problem("job-too-large",
                  "the job would need about " + shown(estimate.memory_bytes / 1048576.0) + " MiB of memory; the limit "
                  "(--job-memory-mb) is " + shown(limits.max_memory_bytes / 1048576.0) + " MiB: reduce the field at the pointer",
                  estimate.memory_pointer.empty() ? estimate.size_pointer : estimate.memory_pointer);
  }
}

JobEstimate validate_job(const json& job, const JobLimits& limits) {
  JobEstimate estimate;
  validate_job(job, limits, estimate);
  return estimate;
}

const JobKind& validate_job(const json& job, const JobLimits& limits, JobEstimate& estimate) {
  const JobKind& kind = validate_job_request(job);
  try {
    estimate = estimate_job(job);
  } catch (const ProblemError&) {
    throw;
  } catch (const std::exception& e) {
    // An estimator that fails on input the schema admitted fails as the run would.
    throw_internal_error(e.what());
  }
  check_job_limits(estimate, limits);
  return kind;
}

}  // namespace aeroresp::api
