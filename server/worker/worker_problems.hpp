#pragma once
// The problems a job gets from the supervisor rather than from its own code: it
// exceeded a per-job limit, or it killed its worker process --max-attempts times (poison).

#include <string>

#include <nlohmann/json.hpp>

namespace aeroresp::server {

// Which per-job limit a job ran into; the name is the problem's "limit" member.
enum class JobLimit { kMemory, kCpu, kWall };

// 422 "job-limit-exceeded": {"limit": "memory" | "cpu" | "wall", "flag": "--job-memory-mb", ...}
// with a detail naming the flag, its value and the mechanism (RLIMIT_AS, RLIMIT_CPU, the
// supervisor's clock).
nlohmann::json job_limit_problem(JobLimit limit, double value);

// 500 "worker-crashed": the job is poison and is not run again. `cause` says how the last
// attempt ended ("signal 11 (SIGSEGV)", "the server process stopped while it ran"); `signal`
// is the signal's name ("SIGSEGV"), empty when none is known.
nlohmann::json worker_crashed_problem(int attempts, int max_attempts, const std::string& cause,
                                      const std::string& signal);

// 409 "job-cancelled" for a parent one of whose shards was cancelled.
nlohmann::json shard_cancelled_problem();

// "SIGSEGV" for 11; "signal N" for a number without a name.
std::string signal_name(int signal);

}  // namespace aeroresp::server
