#include "server/worker/worker_pool.hpp"

#include <signal.h>
#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <thread>
#include <utility>

#include <nlohmann/json.hpp>

#include "api/jobs/job_runner.hpp"
#include "api/validation/problem.hpp"
#include "server/store/result_cache.hpp"
#include "server/store/sqlite/sqlite_database.hpp"
#include "server/worker/worker_problems.hpp"
#include "server/worker/worker_protocol.hpp"

namespace aeroresp::server {

bool is_finished_status(const std::string& status) {
  return status == "succeeded" || status == "failed" || status == "cancelled";
}

WorkerPool::WorkerPool(JobStore& store, const WorkerPoolOptions& options)
    : store_(store), options_(options) {
  subscription_ = store_.subscribe([this](const StoreEvent& event) { on_store_event(event); });
  const int count = options_.workers < 0 ? 0 : options_.workers;
  threads_.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) threads_.emplace_back([this] { run_worker(); });
  keeper_ = std::thread([this] { run_keeper(); });
}

void WorkerPool::on_store_event(const StoreEvent& event) {
  switch (event.type) {
    case StoreEvent::Type::job_queued:
    case StoreEvent::Type::reconnected:  // jobs may have been queued while we could not hear
      {
        std::lock_guard lock(mutex_);
        ++pending_notifications_;
      }
      work_cv_.notify_all();
      break;
    case StoreEvent::Type::job_changed:
      changed();
      break;
    case StoreEvent::Type::job_ended:
      {
        std::lock_guard lock(mutex_);
        ++ends_seen_;
        ++changes_;
      }
      end_cv_.notify_all();
      change_cv_.notify_all();
      break;
    case StoreEvent::Type::cache_cleared:
      break;
  }
}

void WorkerPool::run_keeper() {
  std::unique_lock lock(mutex_);
  while (!stopping_ || busy_ > 0) {
    keeper_cv_.wait_for(lock, options_.heartbeat);
    if (stopping_ && busy_ == 0) break;
    // A worker that has not shown it is alive keeps no lease: on a shared store another node
    // takes its job over once the lease runs out (this node kills it after worker_silence).
    std::vector<JobLease> held;
    const auto now = std::chrono::steady_clock::now();
    for (const JobLease& lease : held_) {
      const auto it = live_.find(lease.id);
      if (it != live_.end() && it->second.attempt == lease.attempt &&
          now - std::min(it->second.heard, it->second.busy) > options_.stuck_after) {
        continue;
      }
      held.push_back(lease);
    }
    lock.unlock();
    std::size_t expired = 0;
    try {
      store_.renew_leases(held);  // first: a node that was paused keeps what nobody took over
      expired = store_.requeue_expired();
    } catch (const std::exception&) {
      // The store is unreachable: the next heartbeat tries again.
    }
    lock.lock();
    if (expired > 0) {
      pending_notifications_ += expired;
      work_cv_.notify_all();
    }
  }
}

WorkerPool::~WorkerPool() { stop(); }

void WorkerPool::notify(std::size_t jobs) {
  if (jobs == 0) return;
  {
    std::lock_guard lock(mutex_);
    // More wake-ups than workers would only send idle workers round the claim loop again.
    pending_notifications_ += std::min<std::size_t>(jobs, static_cast<std::size_t>(std::max(1, options_.workers)));
  }
  if (jobs == 1) {
    work_cv_.notify_one();
  } else {
    work_cv_.notify_all();
  }
}

void WorkerPool::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_cv_.notify_all();
  end_cv_.notify_all();
  change_cv_.notify_all();
  for (std::thread& thread : threads_) {
    if (thread.joinable()) thread.join();
  }
  keeper_cv_.notify_all();
  if (keeper_.joinable()) keeper_.join();
  if (subscription_ != 0) {
    store_.unsubscribe(subscription_);
    subscription_ = 0;
  }
}

std::uint64_t WorkerPool::jobs_ended() const {
  std::lock_guard lock(mutex_);
  return jobs_ended_;
}

bool WorkerPool::ensure_worker(std::unique_ptr<WorkerProcess>& worker) {
  if (worker && worker->alive()) return true;
  if (worker) {
    // Died while idle (the OOM killer, a kill by hand): no job was lost.
    const WorkerExit exit = worker->reap();
    log_worker("worker " + std::to_string(worker->pid()) + " ended while idle (" + exit.describe() + ")");
    worker.reset();
  }
  try {
    worker = WorkerProcess::spawn(*options_.processes);
    std::lock_guard lock(mutex_);
    ++workers_started_;
    return true;
  } catch (const std::exception& e) {
    log_worker(e.what());
    return false;
  }
}

namespace {

// A result spooled from a worker's socket, read back in pieces by the store's write.
class SpooledResultReader final : public ResultReader {
 public:
  explicit SpooledResultReader(std::shared_ptr<const worker_protocol::SpooledField> field) : field_(std::move(field)) {}
  std::size_t size() const noexcept override { return static_cast<std::size_t>(field_->size()); }
  bool read(std::size_t offset, char* out, std::size_t n) override { return field_->read(offset, out, n); }

 private:
  std::shared_ptr<const worker_protocol::SpooledField> field_;
};

}  // namespace

bool WorkerPool::write_outcome_result(const std::string& id, const Outcome& outcome, int attempt) {
  if (!options_.processes) return store_.complete(id, outcome.result, attempt);
  if (outcome.result_spool) return store_.complete_from(id, *outcome.result_spool, attempt);
  return store_.complete_text(id, outcome.result_text, attempt);
}

namespace {
// A write refused for want of room: SQLite's SQLITE_FULL or PostgreSQL's class 53 (StorageFull).
bool pool_storage_is_full(const std::exception& e) {
  if (dynamic_cast<const StorageFull*>(&e) != nullptr) return true;
  const auto* db = dynamic_cast<const DatabaseError*>(&e);
  return db != nullptr && (db->code() & 0xff) == SQLITE_FULL;
}
}  // namespace

void WorkerPool::run_worker() {
  std::unique_ptr<WorkerProcess> worker;  // process mode: this thread's worker process
  while (true) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) break;
    }
    if (options_.processes && !ensure_worker(worker)) {
      // Cannot start a worker: leave the queue alone and try again a little later.
      std::unique_lock lock(mutex_);
      work_cv_.wait_for(lock, std::chrono::seconds(1), [this] { return stopping_; });
      continue;
    }
    {
      // While results cannot be written (a full disk) claims pause; one probe claim goes ahead
      // at the end of each pause, which doubles until a result is written.
      std::unique_lock lock(mutex_);
      if (!storage_full_.empty()) {
        work_cv_.wait_until(lock, claims_paused_until_, [this] {
          return stopping_ || storage_full_.empty() || std::chrono::steady_clock::now() >= claims_paused_until_;
        });
        if (stopping_) break;
        if (!storage_full_.empty()) {
          if (std::chrono::steady_clock::now() < claims_paused_until_) continue;  // another thread probes
          claims_paused_until_ = std::chrono::steady_clock::now() + storage_backoff_;
        }
      }
    }
    {
      // A claim in flight counts as busy: the store may already show the job running, and a
      // shutdown that saw busy_ == 0 here would give it back instead of letting it finish
      // within the grace (the flaky GracefulShutdown test: PostgreSQL's claim is slower).
      std::lock_guard lock(mutex_);
      if (stopping_) break;
      ++busy_;
    }
    std::optional<JobRecord> job;
    try {
      job = store_.claim_next();
    } catch (const std::exception& e) {
      if (pool_storage_is_full(e)) note_storage_full(e.what());
      job.reset();  // a locked or full database: try again after the idle wait
    }
    if (!job) {
      {
        std::lock_guard lock(mutex_);
        --busy_;
      }
      idle_cv_.notify_all();
    }
    if (job) {
      {
        std::lock_guard lock(mutex_);
        held_.push_back({job->id, job->attempts});
      }
      run_one(*job, worker);
      {
        std::lock_guard lock(mutex_);
        --busy_;
        std::erase_if(held_, [&](const JobLease& l) { return l.id == job->id && l.attempt == job->attempts; });
      }
      idle_cv_.notify_all();
      continue;
    }
    std::unique_lock lock(mutex_);
    work_cv_.wait_for(lock, options_.idle_poll,
                      [this] { return stopping_ || pending_notifications_ > 0; });
    if (pending_notifications_ > 0) --pending_notifications_;
  }
  worker.reset();  // closes its socket; it exits
}

void WorkerPool::changed() {
  {
    std::lock_guard lock(mutex_);
    ++changes_;
  }
  change_cv_.notify_all();
}

void WorkerPool::log_worker(const std::string& line) const {
  if (!options_.on_worker_log) return;
  try {
    options_.on_worker_log(line);
  } catch (...) {
  }
}

std::uint64_t WorkerPool::workers_started() const {
  std::lock_guard lock(mutex_);
  return workers_started_;
}

std::uint64_t WorkerPool::workers_lost() const {
  std::lock_guard lock(mutex_);
  return workers_lost_;
}

std::vector<StuckWorker> WorkerPool::stuck_workers() const {
  std::vector<StuckWorker> stuck;
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  for (const auto& [id, live] : live_) {
    const auto silent = now - live.heard, idle = now - live.busy;
    if (silent > options_.stuck_after) {
      stuck.push_back({id, live.attempt, std::chrono::duration<double>(silent).count(), "no heartbeat"});
    } else if (idle > options_.stuck_after) {
      stuck.push_back({id, live.attempt, std::chrono::duration<double>(idle).count(), "no CPU time"});
    }
  }
  return stuck;
}

std::string WorkerPool::storage_full() const {
  std::lock_guard lock(mutex_);
  return storage_full_;
}

void WorkerPool::note_storage_full(const std::string& what) {
  std::lock_guard lock(mutex_);
  if (storage_full_.empty()) {
    storage_backoff_ = options_.storage_full_backoff;
  } else {
    storage_backoff_ = std::min(storage_backoff_ * 2, options_.storage_full_backoff_max);
  }
  storage_full_ = "the job store has no room for writes (" + what + "): results wait in the queue until there is space";
  claims_paused_until_ = std::chrono::steady_clock::now() + storage_backoff_;
}

std::string WorkerPool::give_back_for_storage(const JobRecord& job, const std::string& what,
                                              const std::function<std::string()>& refused,
                                              const std::function<bool()>& write_result) {
  note_storage_full(what);
  const std::string waiting =
      "the disk of the job store was full when the result was written; it is written (or the job runs "
      "again) once there is space, and this attempt does not count";
  // Back to the queue, the attempt spared, when that small write still fits.
  try {
    return store_.requeue_for(job.id, job.attempts, {"storage-full", waiting, true}) ? "queued" : refused();
  } catch (const std::exception& e) {
    if (!pool_storage_is_full(e)) throw;
  }
  // Not even that fits: this worker keeps the result and writes it once space returns; the job
  // object says so meanwhile (waiting_for_storage).
  {
    std::lock_guard lock(mutex_);
    waiting_storage_[job.id] = waiting;
  }
  struct Waiting {
    WorkerPool& pool;
    const std::string& id;
    ~Waiting() {
      std::lock_guard lock(pool.mutex_);
      pool.waiting_storage_.erase(id);
    }
  } waiting_entry{*this, job.id};
  changed();
  auto pause = options_.storage_full_backoff;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      // A shutdown does not wait for space: the job stays running in the store and is re-queued
      // at the next open (SQLite) or when its lease runs out.
      if (stopping_) throw std::runtime_error("the disk stayed full until the shutdown");
      work_cv_.wait_for(lock, pause, [this] { return stopping_; });
      if (stopping_) throw std::runtime_error("the disk stayed full until the shutdown");
    }
    pause = std::min(pause * 2, options_.storage_full_backoff_max);
    try {
      if (!write_result()) return refused();
      std::lock_guard lock(mutex_);
      storage_full_.clear();  // written: there is space again
      work_cv_.notify_all();
      return "succeeded";
    } catch (const DatabaseError& e) {
      if ((e.code() & 0xff) != SQLITE_FULL) throw;
      note_storage_full(e.what());
    } catch (const StorageFull& e) {
      note_storage_full(e.what());
    } catch (const StoreReplaced&) {
      throw;
    } catch (const StoreUnavailable&) {
      // unreachable for a moment: try again
    }
  }
}

std::optional<std::string> WorkerPool::waiting_for_storage(const std::string& id) const {
  std::lock_guard lock(mutex_);
  const auto it = waiting_storage_.find(id);
  if (it == waiting_storage_.end()) return std::nullopt;
  return it->second;
}

void WorkerPool::emit(const JobEvent& event) const {
  if (!options_.on_job_event) return;
  try {
    options_.on_job_event(event);
  } catch (...) {
    // A logger's failure is not the job's.
  }
}

namespace {

// Runs a store write, retrying while the store is unreachable (a database restart) for up to
// `window`; other errors, and the last unavailability, propagate.
template <typename Write>
auto retry_while_unavailable(Write write, std::chrono::milliseconds window) {
  const auto until = std::chrono::steady_clock::now() + window;
  auto pause = std::chrono::milliseconds(50);
  while (true) {
    try {
      return write();
    } catch (const StoreUnavailable&) {
      if (std::chrono::steady_clock::now() + pause >= until) throw;
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::milliseconds(2000));
    }
  }
}

}  // namespace

bool WorkerPool::keep_going(const JobRecord& job, double fraction, ProgressState& state) {
  if (give_back_.load()) {
    state.given_back = true;
    return false;
  }
  if (fraction - state.written >= options_.progress_write_step || (fraction >= 1.0 && state.written < 1.0)) {
    bool recorded = false;
    try {
      recorded = store_.set_progress(job.id, fraction, job.attempts);
    } catch (const StoreReplaced&) {
      throw;  // nothing this job writes would last
    } catch (const StoreUnavailable&) {
      return true;  // progress is advisory: carry on, the end is retried
    } catch (const DatabaseError&) {
      return true;  // a full disk: likewise (the result's write says what happens next)
    } catch (const StorageFull&) {
      return true;  // PostgreSQL without room: likewise
    }
    if (!recorded) {
      state.write_refused = true;
      return false;
    }
    state.written = fraction;
    changed();
    return true;
  }
  try {
    return !store_.cancel_requested(job.id);
  } catch (const StoreUnavailable&) {
    return true;
  }
}

WorkerPool::Outcome WorkerPool::run_in_thread(const JobRecord& job, ProgressState& state) {
  // Returns false (-> api::JobCancelled) on a DELETE, a lost lease, or when the shutdown grace
  // is over.
  api::JobContext context([&](double fraction) { return keep_going(job, fraction, state); }, options_.cache);
  Outcome outcome;
  try {
    outcome.result = api::run_job(job.request, context);
    api::require_finite_result(outcome.result);  // as the worker process checks its result
    outcome.end = Outcome::End::kResult;
  } catch (const api::JobCancelled&) {
    outcome.end = Outcome::End::kStopped;
  } catch (const api::ProblemError& e) {
    outcome.end = Outcome::End::kProblem;
    outcome.problem = e.problem().to_json();
  } catch (const std::exception& e) {
    outcome.end = Outcome::End::kProblem;
    outcome.problem = api::internal_error_problem(e.what()).to_json();
  }
  return outcome;
}

// One job's run in a worker process: its deadlines, whether it was asked to stop (a DELETE, a
// lost lease or the end of the shutdown grace), and the worker's liveness as last heard. run()
// is the loop; each step it takes is one member below, and a step that ends the run returns
// its Outcome.
class WorkerPool::ProcessRun {
 public:
  using clock = std::chrono::steady_clock;

  ProcessRun(WorkerPool& pool, const JobRecord& job, const std::string& request_text, ProgressState& state,
             std::unique_ptr<WorkerProcess>& worker)
      : pool_(pool), job_(job), request_text_(request_text), state_(state), worker_(worker), started_(clock::now()) {
    wall_deadline_ = pool_.options_.job_wall_s > 0.0
                         ? started_ + std::chrono::duration_cast<clock::duration>(
                                          std::chrono::duration<double>(pool_.options_.job_wall_s))
                         : clock::time_point::max();
    next_check_ = started_ + pool_.options_.cancel_poll;
    heard_ = busy_ = shared_at_ = started_;
    std::lock_guard lock(pool_.mutex_);
    pool_.live_[job_.id] = Liveness{job_.attempts, started_, started_};
  }
  ~ProcessRun() {
    std::lock_guard lock(pool_.mutex_);
    pool_.live_.erase(job_.id);
  }
  ProcessRun(const ProcessRun&) = delete;
  ProcessRun& operator=(const ProcessRun&) = delete;

  Outcome run() {
    namespace wp = worker_protocol;
    try {
      worker_->send({wp::Type::kJob, {request_text_}});
      while (true) {
        const auto now = clock::now();
        if (auto ended = past_a_deadline(now)) return std::move(*ended);
        look_for_a_stop(now);
        std::optional<wp::Frame> frame = worker_->receive(wait_from(now));
        if (!frame) {
          if (auto ended = judge_silence()) return std::move(*ended);
          continue;
        }
        if (auto ended = take_frame(*frame)) return std::move(*ended);
      }
    } catch (const worker_protocol::ProtocolError&) {
      // The worker died (end of stream, a broken pipe) or spoke nonsense.
    } catch (const std::exception&) {
      // The store or the cache failed: the job's state is the store's to recover (run_one); the
      // worker is not trusted to be in step any more.
      if (worker_) lose_worker(true);
      throw;
    }
    return after_the_worker_ended();
  }

 private:
  // The wall-clock limit, or a stop asked for yield_timeout ago that the job did not heed at a
  // progress report: whatever loop it is in, it ends here.
  std::optional<Outcome> past_a_deadline(clock::time_point now) {
    Outcome outcome;
    if (now >= wall_deadline_) {
      lose_worker(true);
      outcome.end = Outcome::End::kProblem;
      outcome.problem = job_limit_problem(JobLimit::kWall, pool_.options_.job_wall_s);
      return outcome;
    }
    if (stop_wanted_since_ && now - *stop_wanted_since_ >= pool_.options_.yield_timeout) {
      lose_worker(true);
      outcome.end = Outcome::End::kStopped;
      return outcome;
    }
    return std::nullopt;
  }

  // Every cancel_poll: the end of the shutdown grace, or a DELETE recorded in the store.
  void look_for_a_stop(clock::time_point now) {
    if (now < next_check_) return;
    next_check_ = now + pool_.options_.cancel_poll;
    if (stop_wanted_since_) return;
    if (pool_.give_back_.load()) {
      state_.given_back = true;
      stop_wanted_since_ = now;
      return;
    }
    try {
      if (pool_.store_.cancel_requested(job_.id)) stop_wanted_since_ = now;
    } catch (const StoreUnavailable&) {
    }
  }

  // How long to wait for the worker's next message: until the next check or deadline.
  std::chrono::milliseconds wait_from(clock::time_point now) const {
    auto until = std::min(next_check_, wall_deadline_);
    if (stop_wanted_since_) until = std::min(until, *stop_wanted_since_ + pool_.options_.yield_timeout);
    return std::chrono::duration_cast<std::chrono::milliseconds>(until - now) + std::chrono::milliseconds(1);
  }

  // After a wait that found nothing to read: a worker silent (no heartbeat: SIGSTOP) or blocked
  // (no CPU time and no message) beyond worker_silence is killed, and the job runs again. Judged
  // only here, so a supervisor that was itself held up (a slow store write) reads the heartbeats
  // that queued meanwhile first.
  std::optional<Outcome> judge_silence() {
    const auto waited = clock::now();
    share_liveness(waited, true);
    const auto silence = pool_.options_.worker_silence;
    if (silence.count() <= 0 || (waited - heard_ <= silence && waited - busy_ <= silence)) return std::nullopt;
    const bool silent = waited - heard_ > silence;
    const double seconds = std::chrono::duration<double>(waited - (silent ? heard_ : busy_)).count();
    char text[160];
    std::snprintf(text, sizeof text, "%s for %.1f s: the worker was stopped or hung and is killed",
                  silent ? "no heartbeat" : "no CPU time and no message", seconds);
    lose_worker(true);
    Outcome outcome;
    outcome.end = Outcome::End::kCrashed;
    outcome.crash = text;
    outcome.unresponsive = true;
    return outcome;
  }

  // One message of the worker: answered (progress, cache), or the job's end.
  std::optional<Outcome> take_frame(worker_protocol::Frame& frame) {
    namespace wp = worker_protocol;
    const auto received = clock::now();
    heard_ = received;
    if (frame.type != wp::Type::kHeartbeat) busy_ = received;
    share_liveness(received, false);
    Outcome outcome;
    switch (frame.type) {
      case wp::Type::kHeartbeat:
        take_heartbeat(frame, received);
        return std::nullopt;
      case wp::Type::kProgress:
        answer_progress(frame);
        return std::nullopt;
      case wp::Type::kCacheFind:
        answer_cache_find(frame);
        return std::nullopt;
      case wp::Type::kCacheStore:
        take_cache_store(frame);
        return std::nullopt;
      case wp::Type::kResult:
        outcome.end = Outcome::End::kResult;
        outcome.result_text = std::move(frame.fields.at(0));
        if (frame.spooled) outcome.result_spool = std::make_shared<SpooledResultReader>(frame.spooled);
        return outcome;
      case wp::Type::kProblem:
        outcome.end = Outcome::End::kProblem;
        outcome.problem = nlohmann::json::parse(frame.fields.at(0));
        if (frame.fields.size() > 1 && frame.fields[1] == "retire") worker_.reset();  // it exits
        return outcome;
      case wp::Type::kCancelled:
        outcome.end = Outcome::End::kStopped;
        return outcome;
      default:
        throw wp::ProtocolError("unexpected frame from the worker");
    }
  }

  // A heartbeat carries the CPU time of the worker's job thread: busy while it advances.
  void take_heartbeat(const worker_protocol::Frame& frame, clock::time_point received) {
    std::uint64_t ns = 0;
    if (frame.fields.size() == 1 && frame.fields[0].size() == sizeof ns) std::memcpy(&ns, frame.fields[0].data(), sizeof ns);
    if (ns != cpu_ns_) {
      cpu_ns_ = ns;
      busy_ = received;
    }
  }

  // "go", or "stop" once a stop is wanted (the progress write, fenced by the attempt, may say so).
  void answer_progress(const worker_protocol::Frame& frame) {
    namespace wp = worker_protocol;
    double fraction = 0.0;
    if (frame.fields.size() == 1 && frame.fields[0].size() == sizeof fraction) {
      std::memcpy(&fraction, frame.fields[0].data(), sizeof fraction);
    }
    const bool go = !stop_wanted_since_ && pool_.keep_going(job_, fraction, state_);
    if (!go && !stop_wanted_since_) stop_wanted_since_ = clock::now();
    worker_->send({go ? wp::Type::kGo : wp::Type::kStop, {}});
  }

  // A hit on bytes the worker already holds (their checksum is the lookup's third field) is
  // answered without them: a band's prepared kernels are megabytes.
  void answer_cache_find(const worker_protocol::Frame& frame) {
    namespace wp = worker_protocol;
    CacheStore::HeldLookup found;
    if (pool_.options_.cache != nullptr && (frame.fields.size() == 2 || frame.fields.size() == 3)) {
      found = find_held(*pool_.options_.cache, frame.fields[0], frame.fields[1],
                        frame.fields.size() == 3 ? std::string_view(frame.fields[2]) : std::string_view());
    }
    if (!found.hit) {
      worker_->send({wp::Type::kCacheMiss, {}});
    } else if (found.same) {
      worker_->send({wp::Type::kCacheHit, {}});
    } else {
      worker_->send({wp::Type::kCacheHit, {std::move(found.bytes), std::move(found.checksum)}});
    }
  }

  // A spooled entry is read back only for a cache that keeps it: without one its bytes never
  // come into memory.
  void take_cache_store(worker_protocol::Frame& frame) {
    if (pool_.options_.cache == nullptr || frame.fields.size() != 3) return;
    if (frame.spooled) {
      frame.fields[2].resize(static_cast<std::size_t>(frame.spooled->size()));
      if (!frame.spooled->read(0, frame.fields[2].data(), frame.fields[2].size())) return;
    }
    pool_.options_.cache->store(frame.fields[0], frame.fields[1], frame.fields[2]);
  }

  // The worker's stream ended without an end of the job: past the CPU limit (SIGXCPU), stopped
  // as asked, or crashed.
  Outcome after_the_worker_ended() {
    const WorkerExit exit = lose_worker(false);
    Outcome outcome;
    if (exit.signaled && exit.signal == SIGXCPU && pool_.options_.processes->job_cpu_s > 0.0) {
      outcome.end = Outcome::End::kProblem;
      outcome.problem = job_limit_problem(JobLimit::kCpu, pool_.options_.processes->job_cpu_s);
      return outcome;
    }
    if (stop_wanted_since_) {
      outcome.end = Outcome::End::kStopped;
      return outcome;
    }
    outcome.end = Outcome::End::kCrashed;
    outcome.crash = exit.describe();
    outcome.signal = exit.signaled ? signal_name(exit.signal) : "";
    return outcome;
  }

  // Shared with the keeper and health at most every 100 ms (or now, when forced).
  void share_liveness(clock::time_point now, bool force) {
    if (!force && now - shared_at_ < std::chrono::milliseconds(100)) return;
    shared_at_ = now;
    std::lock_guard lock(pool_.mutex_);
    if (auto it = pool_.live_.find(job_.id); it != pool_.live_.end()) {
      it->second.heard = heard_;
      it->second.busy = busy_;
    }
  }

  // The worker is killed (or died): counted and forgotten; the next claim starts a new one.
  WorkerExit lose_worker(bool killed) {
    const WorkerExit exit = killed ? worker_->kill() : worker_->reap();
    worker_.reset();
    std::lock_guard lock(pool_.mutex_);
    ++pool_.workers_lost_;
    return exit;
  }

  WorkerPool& pool_;
  const JobRecord& job_;
  const std::string& request_text_;
  ProgressState& state_;
  std::unique_ptr<WorkerProcess>& worker_;
  const clock::time_point started_;
  clock::time_point wall_deadline_, next_check_;
  std::optional<clock::time_point> stop_wanted_since_;
  // When the worker last sent anything, and when its job thread last used CPU (or sent anything
  // but a heartbeat); shared with the keeper and health every 100 ms.
  clock::time_point heard_, busy_, shared_at_;
  std::uint64_t cpu_ns_ = 0;
};

WorkerPool::Outcome WorkerPool::run_in_process(const JobRecord& job, const std::string& request_text, ProgressState& state,
                                               std::unique_ptr<WorkerProcess>& worker) {
  return ProcessRun(*this, job, request_text, state, worker).run();
}

std::string WorkerPool::refused_write(const JobRecord& job, std::string& detail) {
  const std::optional<JobRecord> now = store_.get(job.id, false);
  if (now && now->status == "cancelled") return "cancelled";
  detail = "attempt " + std::to_string(job.attempts) + "'s write refused (its lease was lost): the job is " +
           (now ? now->status + ", attempt " + std::to_string(now->attempts) +
                      (now->node.empty() ? std::string() : " on node " + now->node)
                : std::string("gone"));
  return "lease_lost";
}

bool WorkerPool::mark_started(const JobRecord& job) {
  bool started = false;
  try {
    started = store_.set_progress(job.id, 0.0, job.attempts);
  } catch (const std::exception& e) {
    if (!pool_storage_is_full(e)) throw;
    started = true;  // the claim was written; progress 0 is advisory
  }
  if (!started) return false;  // cancelled before it started (the store has ended it), or lost
  changed();
  emit({job.id, job.kind, "running", 0.0, job.attempts, ""});
  return true;
}

std::vector<std::string> WorkerPool::every_shard_result(const JobRecord& job) const {
  std::vector<std::string> texts = store_.shard_results(job.id);
  if (static_cast<int>(texts.size()) != job.shards_total) {
    throw std::runtime_error("the results of " + std::to_string(job.shards_total) + " shards were expected, " +
                             std::to_string(texts.size()) + " found");
  }
  return texts;
}

JobRecord WorkerPool::with_shard_results(const JobRecord& job) const {
  JobRecord parent = job;
  nlohmann::json parts = nlohmann::json::array();
  for (const std::string& text : every_shard_result(job)) parts.push_back(nlohmann::json::parse(text));
  parent.request["shard_results"] = std::move(parts);
  return parent;
}

std::string WorkerPool::request_text_with_shard_results(const JobRecord& job) const {
  const std::vector<std::string> texts = every_shard_result(job);
  nlohmann::json request = job.request;
  request.erase("shard_results");
  std::string text = request.dump();  // an object: ends in '}'
  std::size_t bytes = text.size() + 20;
  for (const std::string& part : texts) bytes += part.size() + 1;
  text.pop_back();
  text.reserve(bytes);
  text += text.size() > 1 ? ",\"shard_results\":[" : "\"shard_results\":[";
  for (std::size_t i = 0; i < texts.size(); ++i) {
    if (i > 0) text += ',';
    text += texts[i];
  }
  text += "]}";
  return text;
}

WorkerPool::JobEnd WorkerPool::record_stopped(const JobRecord& job, const ProgressState& state) {
  JobEnd end;
  if (state.given_back) {
    if (retry_while_unavailable([&] { return store_.requeue(job.id, job.attempts); }, options_.end_retry)) {
      end.state = "queued";
      std::lock_guard lock(mutex_);
      ++given_back_;
    } else {
      end.state = refused_write(job, end.detail);
    }
  } else if (state.write_refused) {
    end.state = refused_write(job, end.detail);
  } else {
    // A cancel was requested: this ends it cancelled (or is refused if the lease was lost).
    retry_while_unavailable([&] { return store_.complete(job.id, nlohmann::json::object(), job.attempts); },
                            options_.end_retry);
    end.state = refused_write(job, end.detail);
  }
  return end;
}

WorkerPool::JobEnd WorkerPool::record_result(const JobRecord& job, const Outcome& outcome) {
  JobEnd end;
  const auto write = [&] { return write_outcome_result(job.id, outcome, job.attempts); };
  try {
    end.state = retry_while_unavailable(write, options_.end_retry) ? "succeeded" : refused_write(job, end.detail);
    std::lock_guard lock(mutex_);
    if (!storage_full_.empty()) {
      storage_full_.clear();  // a result was written: there is space again
      work_cv_.notify_all();
    }
  } catch (const std::exception& e) {
    if (!pool_storage_is_full(e)) throw;
    // Nothing is wrong with the job: it waits in the queue until its result fits.
    end.state = give_back_for_storage(job, e.what(), [&] { return refused_write(job, end.detail); }, write);
    if (end.state == "queued") end.detail = "the disk is full: re-queued, its attempt spared";
    if (end.state == "succeeded") end.detail = "written after the disk had been full";
  }
  return end;
}

WorkerPool::JobEnd WorkerPool::record_problem(const JobRecord& job, const Outcome& outcome) {
  JobEnd end;
  end.detail = outcome.problem.value("title", "");
  end.state = retry_while_unavailable([&] { return store_.fail(job.id, outcome.problem, job.attempts); },
                                      options_.end_retry)
                  ? "failed"
                  : refused_write(job, end.detail);
  return end;
}

// A crashed (or unresponsive) worker's job: failed as poison at max_attempts, else re-queued.
WorkerPool::JobEnd WorkerPool::record_crash(const JobRecord& job, const Outcome& outcome) {
  JobEnd end;
  const int attempt = job.attempts;
  const std::string tried = std::string(outcome.unresponsive ? "worker unresponsive (" : "worker crashed (") +
                            outcome.crash + "), attempt " + std::to_string(attempt - job.spared_attempts) + " of " +
                            std::to_string(options_.max_attempts);
  if (attempt - job.spared_attempts >= options_.max_attempts) {
    const nlohmann::json problem = worker_crashed_problem(attempt, options_.max_attempts, outcome.crash, outcome.signal);
    end.state = retry_while_unavailable([&] { return store_.fail(job.id, problem, attempt); }, options_.end_retry)
                    ? "failed"
                    : refused_write(job, end.detail);
    end.detail = tried + ": failed as poison";
  } else {
    const RequeueReason why{outcome.unresponsive ? "worker-unresponsive" : "worker-crashed", tried, false};
    end.state = retry_while_unavailable([&] { return store_.requeue_for(job.id, attempt, why); }, options_.end_retry)
                    ? "queued"
                    : refused_write(job, end.detail);
    if (end.state == "queued") end.detail = tried + ": re-queued";
  }
  return end;
}

WorkerPool::JobEnd WorkerPool::record_outcome(const JobRecord& job, const Outcome& outcome,
                                              const ProgressState& state) {
  switch (outcome.end) {
    case Outcome::End::kStopped:
      return record_stopped(job, state);
    case Outcome::End::kResult:
      return record_result(job, outcome);
    case Outcome::End::kProblem:
      return record_problem(job, outcome);
    case Outcome::End::kCrashed:
      break;
  }
  return record_crash(job, outcome);
}

void WorkerPool::announce_end(const JobRecord& job, const JobEnd& end, double duration_s) {
  emit({job.id, job.kind, end.state, duration_s, job.attempts, end.detail});
  {
    std::lock_guard lock(mutex_);
    ++jobs_ended_;
    ++ends_seen_;
    ++changes_;
  }
  end_cv_.notify_all();
  change_cv_.notify_all();
}

void WorkerPool::run_one(const JobRecord& job, std::unique_ptr<WorkerProcess>& worker) {
  const auto started = std::chrono::steady_clock::now();
  JobEnd end;
  try {
    if (!mark_started(job)) {
      end.state = refused_write(job, end.detail);
    } else {
      ProgressState state;
      // A sharded parent runs once its shards have all succeeded, on their results in shard order.
      const bool parent = job.shards_total > 0;
      const Outcome outcome =
          options_.processes
              ? run_in_process(job, parent ? request_text_with_shard_results(job) : job.request.dump(), state, worker)
              : run_in_thread(parent ? with_shard_results(job) : job, state);
      end = record_outcome(job, outcome, state);
    }
  } catch (const std::exception& e) {
    // The store could not record the job's end (disk full, database unreachable): the job stays
    // running; it is re-queued at the next open (SQLite) or when its lease runs out.
    end = {"running", std::string("the store could not record the job's end: ") + e.what()};
  }
  announce_end(job, end, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
}

int WorkerPool::shutdown(std::chrono::milliseconds grace) {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_cv_.notify_all();
  {
    std::unique_lock lock(mutex_);
    idle_cv_.wait_for(lock, grace, [this] { return busy_ == 0; });
  }
  give_back_ = true;
  stop();
  std::lock_guard lock(mutex_);
  return given_back_;
}

int WorkerPool::busy() const {
  std::lock_guard lock(mutex_);
  return busy_;
}

void WorkerPool::release_waiters() {
  {
    std::lock_guard lock(mutex_);
    waiters_released_ = true;
  }
  end_cv_.notify_all();
  change_cv_.notify_all();
}

bool WorkerPool::waiters_released() const {
  std::lock_guard lock(mutex_);
  return waiters_released_;
}

std::uint64_t WorkerPool::changes() const {
  std::lock_guard lock(mutex_);
  return changes_;
}

void WorkerPool::wait_for_change(std::uint64_t seen, std::chrono::steady_clock::time_point until) {
  std::unique_lock lock(mutex_);
  change_cv_.wait_until(lock, until, [&] { return stopping_ || waiters_released_ || changes_ != seen; });
}

std::optional<JobRecord> WorkerPool::wait_for_end(const std::string& id,
                                                  std::chrono::steady_clock::time_point deadline,
                                                  std::chrono::milliseconds recheck) {
  while (true) {
    std::uint64_t seen;
    {
      std::lock_guard lock(mutex_);
      seen = ends_seen_;
    }
    std::optional<JobRecord> job = store_.get(id, false);
    if (!job || is_finished_status(job->status)) return job;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return job;
    const auto until = std::min(deadline, now + recheck);
    std::unique_lock lock(mutex_);
    end_cv_.wait_until(lock, until, [&] { return stopping_ || waiters_released_ || ends_seen_ != seen; });
    if (stopping_ || waiters_released_) {
      lock.unlock();
      return store_.get(id, false);
    }
  }
}

}  // namespace aeroresp::server
