#pragma once
// The problem a job raises, for tests of bad input.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"

namespace aeroresp::api::testing {

// Runs `f`, which must throw a ProblemError, and returns its problem.
template <typename F>
Problem problem_from(F&& f) {
  try {
    f();
  } catch (const ProblemError& e) {
    return e.problem();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a ProblemError, got std::exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a ProblemError, nothing was thrown";
  return {};
}

inline Problem problem_of(const nlohmann::json& job) {
  try {
    run_job(job);
  } catch (const ProblemError& e) {
    return e.problem();
  }
  ADD_FAILURE() << "expected a problem for " << job.dump().substr(0, 200);
  return {};
}

}  // namespace aeroresp::api::testing
