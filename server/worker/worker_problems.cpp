#include "server/worker/worker_problems.hpp"

#include <cstdio>
#include <cstring>

#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"

namespace aeroresp::server {

std::string signal_name(int signal) {
  if (const char* abbrev = sigabbrev_np(signal); abbrev != nullptr) return std::string("SIG") + abbrev;
  return "signal " + std::to_string(signal);
}

nlohmann::json job_limit_problem(JobLimit limit, double value) {
  char amount[64];
  std::string name, flag, detail;
  switch (limit) {
    case JobLimit::kMemory:
      name = "memory";
      flag = "--job-memory-mb";
      std::snprintf(amount, sizeof amount, "%.0f MiB", value);
      detail = std::string("the job needed more than the ") + amount +
               " of address space a job may add to its worker process (" + flag + ", RLIMIT_AS)";
      break;
    case JobLimit::kCpu:
      name = "cpu";
      flag = "--job-cpu-s";
      std::snprintf(amount, sizeof amount, "%g s", value);
      detail = std::string("the job used more than ") + amount + " of CPU time (" + flag + ", RLIMIT_CPU)";
      break;
    case JobLimit::kWall:
      name = "wall";
      flag = "--job-wall-s";
      std::snprintf(amount, sizeof amount, "%g s", value);
      detail = std::string("the job ran longer than ") + amount +
               " of wall-clock time and its worker was stopped (" + flag + ")";
      break;
  }
  nlohmann::json problem =
      api::Problem{422, api::problem_type("job-limit-exceeded"), "Job exceeded a resource limit", detail, ""}
          .to_json();
  problem["limit"] = name;
  problem["flag"] = flag;
  problem["limit_value"] = value;
  return problem;
}

nlohmann::json worker_crashed_problem(int attempts, int max_attempts, const std::string& cause,
                                      const std::string& signal) {
  const std::string detail = "the job ended its worker process " + std::to_string(attempts) +
                             (attempts == 1 ? " time" : " times") + " (--max-attempts " +
                             std::to_string(max_attempts) + "), the last time by " + cause +
                             "; it is not run again";
  nlohmann::json problem =
      api::Problem{500, api::problem_type("worker-crashed"), "Job crashed its worker", detail, ""}.to_json();
  problem["attempts"] = attempts;
  problem["signal"] = signal.empty() ? nlohmann::json() : nlohmann::json(signal);
  return problem;
}

nlohmann::json shard_cancelled_problem() {
  return api::make_problem("job-cancelled", "a shard of this job was cancelled, so the job cannot finish").to_json();
}

}  // namespace aeroresp::server
