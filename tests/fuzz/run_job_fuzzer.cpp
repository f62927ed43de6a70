// libFuzzer target: job text -> api::validate_job under small cost limits (the
// submission-time check of POST /v1/jobs) -> api::run_job, the computation itself. Whatever the
// mutation, a job the check admits must run to a result within the limits it was admitted
// under: no crash, no sanitizer report, no 5xx problem or stray exception, a result no larger
// than twice the size limit (estimates are within a factor of two), no run far longer than its
// estimate. Seeds: tests/fuzz/run_job_corpus/ (small jobs of every kind); dictionary job.dict.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include <nlohmann/json.hpp>

#include "api/jobs/job_cost.hpp"
#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"

namespace {

namespace api = aeroresp::api;

// Small enough that a run takes well under a second even under the sanitizers.
api::JobLimits fuzz_limits() {
  api::JobLimits limits;
  limits.max_work = 2.0e5;           // ~0.2 s of one core
  limits.max_result_bytes = 2.0e6;   // 2 MB
  return limits;
}

[[noreturn]] void report(const std::string& what, std::string_view input) {
  std::fprintf(stderr, "run_job_fuzzer: %s\ninput (%zu bytes): %.*s\n", what.c_str(), input.size(),
               static_cast<int>(std::min<std::size_t>(input.size(), 2000)), input.data());
  std::abort();
}

void run_one(std::string_view text) {
  const api::JobLimits limits = fuzz_limits();
  const nlohmann::json job = api::parse_job_text(text);
  const api::JobEstimate estimate = api::validate_job(job, limits);
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json result = api::run_job(job);
  const double elapsed_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  const double bytes = static_cast<double>(result.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).size());
  if (bytes > 2.0 * limits.max_result_bytes) {
    report("result of " + std::to_string(bytes) + " bytes beyond twice the limit (estimate " +
               std::to_string(estimate.result_bytes) + ")",
           text);
  }
  // The sanitizers slow the computation 5-20x; beyond 100x the estimate (and 3 s) it is wrong.
  if (elapsed_us > 100.0 * estimate.work + 3.0e6) {
    report("run took " + std::to_string(elapsed_us) + " us against an estimate of " + std::to_string(estimate.work),
           text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    run_one(text);
  } catch (const api::ProblemError& e) {
    if (e.problem().status >= 500) report("internal problem: " + e.problem().to_json().dump(), text);
  } catch (const std::exception& e) {
    report(std::string("exception escaped as ") + typeid(e).name() + ": " + e.what(), text);
  }
  return 0;
}
