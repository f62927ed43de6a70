#pragma once
// The threads that run queued jobs: each loops JobStore::claim_next -> run ->
// complete | fail, every write fenced by the claim's attempt (server/store/job_store.hpp). Only these
// threads (and the HTTP routes) talk to the store.
//
// With `processes` set (the server), each thread owns one persistent worker process
// (server/worker/worker_process.hpp, server/worker/worker_main.hpp) that runs the job: the thread sends it the
// request, answers its progress reports (go / stop) and cache lookups (proxied to `cache`), and
// records the result or problem it sends back. A worker that dies takes only its job with it:
// the job goes back to the queue, or fails as poison ("worker-crashed") once it has been
// started max_attempts times; the thread starts a new worker. Per-job limits: address space and
// CPU time in the worker (RLIMIT_AS, RLIMIT_CPU), a wall-clock deadline here. A DELETE (seen
// every cancel_poll) is answered "stop" at the job's next progress report; a job that has not
// stopped yield_timeout later is ended by killing its worker. Without `processes` (unit tests)
// the threads run api::run_job themselves: no isolation, no limits.
// Submitters
// call notify() so an idle worker wakes at once; so does a job queued on another node (the
// store's events, PostgreSQL NOTIFY); a worker also looks at the queue every idle_poll on its
// own. A keeper thread renews this node's leases and re-queues jobs whose lease ran out every
// heartbeat. Waiters (the ?wait= long poll, event streams) sleep on wait_for_end /
// wait_for_change, which wake on every job this process ends or another node announces.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "api/jobs/job_context.hpp"
#include "server/store/job_store.hpp"
#include "server/worker/worker_process.hpp"

namespace aeroresp::server {

// A job's state changed in this process: sent for logging and metrics (not under any lock of
// the pool's; keep it quick).
struct JobEvent {
  std::string id;
  std::string kind;
  // running | succeeded | failed | cancelled | queued (given back) | lease_lost (a write of
  // this attempt was refused: another attempt holds the job; detail says which)
  std::string status;
  double duration_s = 0.0;      // for ends: from claim to end
  int attempt = 0;
  std::string detail;           // a failed job's problem title, empty otherwise
};

struct WorkerPoolOptions {
  int workers = 1;  // 0 is allowed: jobs stay queued (tests of cancel, a benchmark of the queue)
  std::chrono::milliseconds idle_poll{500};
  // Lease renewal and expiry check; keep it well below the store's lease (a third of it).
  std::chrono::milliseconds heartbeat{10000};
  // A job's end that the store could not record because it was unreachable is retried this
  // long (a database restart); after that the job's lease runs out and it runs again.
  std::chrono::milliseconds end_retry{30000};
  api::ResultCache* cache = nullptr;  // impulse responses and growth functions; may be null
  // Progress is written to the store when it has moved by this much since the last write (or
  // reaches 1); every report in between still checks for a cancel request.
  double progress_write_step = 0.02;
  std::function<void(const JobEvent&)> on_job_event;

  // Process isolation (see the top of this file); nothing: jobs run in the pool's threads.
  std::optional<WorkerLaunch> processes;
  // Worker processes that could not start or ended while idle, in words (for the log).
  std::function<void(const std::string&)> on_worker_log;
  double job_wall_s = 0.0;  // wall-clock deadline of a job in a worker process; 0: none
  int max_attempts = 2;     // starts of a job whose worker died after which it fails as poison
  std::chrono::milliseconds cancel_poll{100};
  std::chrono::milliseconds yield_timeout{500};
  // Liveness of a worker process: it sends a heartbeat every second while it runs a job
  // (worker_protocol::kHeartbeat, with the CPU time of its job thread). A worker silent this
  // long (stopped: SIGSTOP, a debugger), or whose job thread got no CPU time this long with no
  // other message (blocked), is killed and its job re-queued as "worker-unresponsive" (the
  // attempt counts). 0: never.
  std::chrono::milliseconds worker_silence{30000};
  // Meanwhile: after this long /v1/health reports the slot (stuck_workers) and the keeper stops
  // renewing its lease, so on a shared store another node may take the job over.
  std::chrono::milliseconds stuck_after{3000};
  // A result that met a full disk: the job goes back to the queue (its attempt spared) and claims
  // pause this long, doubling up to storage_full_backoff_max, until a result is written again.
  std::chrono::milliseconds storage_full_backoff{1000};
  std::chrono::milliseconds storage_full_backoff_max{15000};
};

// A worker process that has not shown it is alive for WorkerPoolOptions::stuck_after.
struct StuckWorker {
  std::string job_id;
  int attempt = 0;
  double silent_s = 0.0;
  std::string why;  // "no heartbeat" | "no CPU time"
};

class WorkerPool {
 public:
  // Starts the threads at once.
  WorkerPool(JobStore& store, const WorkerPoolOptions& options);
  ~WorkerPool();  // stop()
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // `jobs` jobs were queued (a sharded ensemble queues its shards at once): wakes as many idle
  // workers, so that none waits for its idle poll while a shard it could run is queued.
  void notify(std::size_t jobs = 1);

  // Asks every worker to stop after its current job and joins them. Idempotent. Jobs still
  // queued stay queued; the store re-queues at next open any job left running.
  void stop();
  // Graceful shutdown: no new claims; running jobs get `grace` to finish, then are stopped at
  // their next progress report and given back to the queue (they run again after a restart).
  // Joins the workers; returns how many jobs were given back.
  int shutdown(std::chrono::milliseconds grace);

  // Sleeps until the job `id` is no longer queued or running, or until `deadline`. Returns the
  // job as last seen (without result); nothing when it is unknown. Re-reads the store when a
  // worker ends a job and at least every `recheck` (a job ended by another process).
  std::optional<JobRecord> wait_for_end(
      const std::string& id, std::chrono::steady_clock::time_point deadline,
      std::chrono::milliseconds recheck = std::chrono::milliseconds(250));

  // Wakes every wait_for_end / wait_for_change sleeper now and makes later calls return at once
  // (the listener is shutting down; long polls answer with the job as it is).
  void release_waiters();
  bool waiters_released() const;

  // Sleeps until some job's status or progress changes in this process (seen != changes()), or
  // until `until`. For progress streams.
  std::uint64_t changes() const;
  void wait_for_change(std::uint64_t seen, std::chrono::steady_clock::time_point until);

  int size() const noexcept { return static_cast<int>(threads_.size()); }
  int busy() const;  // workers running a job now
  // Jobs this pool has ended (succeeded, failed or cancelled while running) since start.
  std::uint64_t jobs_ended() const;
  // Worker processes started (the first of each thread included), and those that died or were
  // killed while running a job.
  std::uint64_t workers_started() const;
  std::uint64_t workers_lost() const;
  // Worker processes silent beyond stuck_after now (for /v1/health).
  std::vector<StuckWorker> stuck_workers() const;
  // Why results cannot be written now (a full disk), empty when they can.
  std::string storage_full() const;
  // Why the job waits with its result in this process (the disk is too full even to re-queue
  // it), nothing when it does not.
  std::optional<std::string> waiting_for_storage(const std::string& id) const;

 private:
  // How a job's run ended, before it is recorded in the store.
  struct Outcome {
    enum class End { kResult, kProblem, kStopped, kCrashed };
    End end = End::kCrashed;
    nlohmann::json result;    // kResult in a thread
    std::string result_text;  // kResult from a worker process (already serialized)
    // kResult from a worker process, spooled to a temporary file (a large result; result_text
    // is then empty): written to the store in pieces, never held whole.
    std::shared_ptr<ResultReader> result_spool;
    nlohmann::json problem;   // kProblem
    std::string crash;        // kCrashed: "signal 11 (SIGSEGV)"
    std::string signal;       // kCrashed: "SIGSEGV" or empty
    bool unresponsive = false;  // kCrashed: killed for silence (worker_silence)
  };
  // Records a kResult outcome: complete, complete_text or, for a spooled result, complete_from.
  bool write_outcome_result(const std::string& id, const Outcome& outcome, int attempt);
  // When a worker process last showed it is alive, per running job (process mode).
  struct Liveness {
    int attempt = 0;
    std::chrono::steady_clock::time_point heard, busy;  // any message; CPU time advanced
  };
  // What the progress reports saw (both modes).
  struct ProgressState {
    double written = 0.0;
    bool given_back = false;      // the shutdown grace is over
    bool write_refused = false;   // the lease was lost
  };
  bool keep_going(const JobRecord& job, double fraction, ProgressState& state);
  Outcome run_in_thread(const JobRecord& job, ProgressState& state);
  // One job in a worker process, its steps (deadlines, stop requests, silence, each message) in
  // ProcessRun (worker_pool.cpp).
  class ProcessRun;
  // `request_text`: the job's request as the worker reads it (a parent's with its shards' results).
  Outcome run_in_process(const JobRecord& job, const std::string& request_text, ProgressState& state,
                         std::unique_ptr<WorkerProcess>& worker);
  bool ensure_worker(std::unique_ptr<WorkerProcess>& worker);
  void log_worker(const std::string& line) const;

  void run_worker();
  void run_keeper();
  // One claimed job: marked started, run, its outcome recorded in the store (each write fenced by
  // the claim's attempt), its end announced. The steps:
  void run_one(const JobRecord& job, std::unique_ptr<WorkerProcess>& worker);
  // How a job left run_one: the state it ended in (succeeded | failed | cancelled | queued |
  // lease_lost | running, when the store could not record it) and why, for the log.
  struct JobEnd {
    std::string state = "running";
    std::string detail;
  };
  // Progress 0 written, fenced: false when the job was cancelled before it started or the claim
  // was lost.
  bool mark_started(const JobRecord& job);
  // A sharded parent's shards' stored results, in shard order; throws unless there is one per shard.
  std::vector<std::string> every_shard_result(const JobRecord& job) const;
  // A sharded parent's request with its shards' results, in shard order.
  JobRecord with_shard_results(const JobRecord& job) const;
  // The same request as text, the shards' stored texts spliced in as they are: no parse of
  // megabytes of results only to write them out again for the worker.
  std::string request_text_with_shard_results(const JobRecord& job) const;
  JobEnd record_outcome(const JobRecord& job, const Outcome& outcome, const ProgressState& state);
  JobEnd record_stopped(const JobRecord& job, const ProgressState& state);  // given back, cancelled or refused
  JobEnd record_result(const JobRecord& job, const Outcome& outcome);       // or re-queued for a full disk
  JobEnd record_problem(const JobRecord& job, const Outcome& outcome);
  JobEnd record_crash(const JobRecord& job, const Outcome& outcome);        // re-queued, or poison
  // After a refused write: "cancelled" (by a DELETE; the store ended it) or "lease_lost", with
  // the attempt that holds the job in `detail`.
  std::string refused_write(const JobRecord& job, std::string& detail);
  void announce_end(const JobRecord& job, const JobEnd& end, double duration_s);
  void on_store_event(const StoreEvent& event);
  void changed();
  void emit(const JobEvent& event) const;
  void note_storage_full(const std::string& what);
  // Gives a job whose result met a full disk back to the queue, its attempt spared; retries the
  // requeue itself while the disk stays full. The state it ended in.
  std::string give_back_for_storage(const JobRecord& job, const std::string& what,
                                    const std::function<std::string()>& refused,
                                    const std::function<bool()>& write_result);

  JobStore& store_;
  WorkerPoolOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable work_cv_;  // notify() and stop()
  std::condition_variable end_cv_;   // a job ended
  bool stopping_ = false;
  bool waiters_released_ = false;
  std::atomic<bool> give_back_{false};  // grace over: running jobs stop and go back to the queue
  std::uint64_t pending_notifications_ = 0;
  std::uint64_t jobs_ended_ = 0;
  std::uint64_t ends_seen_ = 0;  // jobs_ended_ plus ends announced by other nodes
  std::vector<JobLease> held_;   // the claims this pool's workers run now
  std::uint64_t changes_ = 0;
  int busy_ = 0;
  int given_back_ = 0;
  std::uint64_t workers_started_ = 0;
  std::uint64_t workers_lost_ = 0;
  std::map<std::string, Liveness> live_;  // job id -> liveness of the worker running it
  std::string storage_full_;              // why results cannot be written; empty: they can
  std::map<std::string, std::string> waiting_storage_;  // job id -> why its result waits here
  std::chrono::steady_clock::time_point claims_paused_until_{};
  std::chrono::milliseconds storage_backoff_{0};
  std::condition_variable change_cv_;
  std::condition_variable idle_cv_;  // busy_ fell
  std::vector<std::thread> threads_;
  std::thread keeper_;
  std::condition_variable keeper_cv_;
  std::size_t subscription_ = 0;
};

// True for the statuses a job never leaves.
bool is_finished_status(const std::string& status);

}  // namespace aeroresp::server
