#pragma once
// Durable job state for the service: the interface every store backend
// implements — SQLite (server/store/sqlite/sqlite_job_store.*, the embedded default: one file, one process)
// and PostgreSQL (server/store/postgresql/pg_job_store.*: many server nodes share one queue). Routes, workers and
// tests talk to this interface only, so a job behaves the same on either backend.
//
// Life of a job: submit -> queued -> claim_next -> running -> complete | fail | cancelled.
// complete/fail act only on a running job, hence at most once per job.
//
// Claims and fencing. A claim records the claiming node, a new attempt number (JobRecord::
// attempts after the claim) and a lease expiry; the node renews the leases of its running jobs
// (renew_leases) and a job whose lease expired goes back to the queue (requeue_expired), so the
// jobs of a dead node run again elsewhere. The attempt number is the fencing token: a write that
// names an attempt (set_progress, complete, fail, requeue with attempt > 0) changes nothing
// unless that attempt still holds the job, so a node that lost its lease (paused, partitioned)
// cannot overwrite the result of the later attempt. kAnyAttempt (0) writes to whichever attempt
// is running — for tests and single-process tools.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace aeroresp::server {

class CacheStore;

// The store cannot be reached now (PostgreSQL down, a connection lost mid-call): an outage of
// the queue, not of the process. HTTP answers 503 with Retry-After; workers back off and retry.
class StoreUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The store has no room for a write now: PostgreSQL's class 53 (insufficient resources: 53100
// disk_full, 53200 out_of_memory, 53300 too_many_connections). Like SQLite's SQLITE_FULL (a
// DatabaseError) it is transient: a result that meets it waits in the queue, its attempt spared,
// and a submission answers 507.
class StorageFull : public std::runtime_error {
 public:
  StorageFull(std::string sqlstate, const std::string& message)
      : std::runtime_error(message), sqlstate_(std::move(sqlstate)) {}
  const std::string& sqlstate() const noexcept { return sqlstate_; }

 private:
  std::string sqlstate_;
};

// The database file under a running server was deleted or replaced (its identity is not the
// one opened), or its WAL was: every write is refused from then on, since what it wrote would
// be lost; health is degraded until a restart (docs/reliability.md).
class StoreReplaced : public StoreUnavailable {
 public:
  using StoreUnavailable::StoreUnavailable;
};

// A stored result whose bytes do not match the checksum written with them (damaged on disk or
// by hand): it is never served.
class ResultCorrupt : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Why a running job went back to the queue (JobRecord::requeued, the job object's "requeued").
struct RequeueReason {
  std::string reason;  // "worker-crashed" | "worker-unresponsive" | "storage-full"
  std::string detail;  // in words
  // The attempt is not counted towards max_attempts (the job did nothing wrong: the disk was
  // full when its result was written).
  bool spare_attempt = false;
};

struct JobRecord {
  std::string id;
  std::string kind;
  std::string status;  // queued | running | succeeded | failed | cancelled
  double progress = 0.0;
  // RFC 3339 UTC with milliseconds ("2025-01-31T12:00:00.123Z"); empty when unset.
  std::string submitted_at, started_at, finished_at;
  int priority = 0;
  nlohmann::json request;
  std::optional<nlohmann::json> result;  // absent unless asked for, or when none
  std::optional<nlohmann::json> error;   // the RFC 9457 problem of a failed job
  std::optional<std::string> idempotency_key;
  // Times a worker started the job (a crash or a lost lease costs one); after a claim, the
  // attempt number that fences the claimer's writes.
  int attempts = 0;
  // Attempts that do not count towards max_attempts (RequeueReason::spare_attempt); poison is
  // attempts - spared_attempts >= max_attempts.
  int spared_attempts = 0;
  // The last time the job went back to the queue from running: {"reason", "detail", "attempt"}.
  std::optional<nlohmann::json> requeued;
  bool cancel_requested = false;  // DELETE of a running job, seen at its next progress step
  std::string node;               // the node that claimed it last; empty before any claim
  // Shards: a parent job has shards_total > 0 and is claimable only once
  // all of them have succeeded; a shard names its parent and its index.
  int shards_total = 0, shards_done = 0;
  std::string parent;
  int shard = -1;
  // A parent's view of its shards, read with it: the earliest start of a shard (empty: none has
  // started) and the sum of their progress (a succeeded shard counts 1).
  std::string shards_started_at;
  double shards_progress = 0.0;

  // The DESIGN §3 job object; unset timestamps and a missing error are null. A sharded parent
  // reads as one job: running from its first shard's start (while it waits for the rest) and
  // its progress over its shards and its own run (shown_status, shown_progress).
  nlohmann::json to_json() const;
  std::string shown_status() const;
  double shown_progress() const;
};

// A finished job's stored result read in pieces, so a result of many megabytes is streamed,
// never held whole.
class ResultReader {
 public:
  virtual ~ResultReader() = default;
  virtual std::size_t size() const noexcept = 0;
  // Copies bytes [offset, offset + n) into out; false past the end or on a read error.
  virtual bool read(std::size_t offset, char* out, std::size_t n) = 0;
};

// Reads all of `source` into `piece`, piece.size() bytes at a time, calling each(offset, n) after
// each read (both backends' complete_from); throws, naming job `id`, when the spool cannot be read.
template <typename Each>
void read_result_pieces(const std::string& id, ResultReader& source, std::string& piece, Each each) {
  for (std::size_t offset = 0; offset < source.size();) {
    const std::size_t n = std::min(piece.size(), source.size() - offset);
    if (!source.read(offset, piece.data(), n)) {
      throw std::runtime_error("the result of job '" + id + "' could not be read back from its spool file");
    }
    each(offset, n);
    offset += n;
  }
}

// What /v1/health reports about the store.
struct StoreHealth {
  std::string backend;  // "sqlite" | "postgresql"
  bool reachable = false;
  std::string detail;   // the file, or the server and database (never a password)
  // Non-empty while the store refuses writes although it answers (the SQLite file was deleted or
  // replaced under the server): {reason slug, words}.
  std::string degraded_reason, degraded_detail;
};

// A change another node (or this one) announced through the store (PostgreSQL LISTEN/NOTIFY);
// the SQLite backend sends none (it has no other process to hear from).
struct StoreEvent {
  enum class Type { job_queued, job_changed, job_ended, cache_cleared, reconnected };
  Type type = Type::job_queued;
  std::string job_id;  // for job_changed / job_ended
};

// A claim a worker holds: the job and the attempt that fences its writes.
struct JobLease {
  std::string id;
  int attempt = 0;
};

// Where a store runs and how long its leases last; both backends honour the same fields.
struct StoreOptions {
  std::string node;                        // empty: "<hostname>-<pid>"
  std::chrono::milliseconds lease{30000};  // a claim's lifetime without renewal
  int connections = 8;                     // PostgreSQL: the pool's size per node
  // Poison jobs: a job found running when its worker is gone — at open (a crash of
  // the server) or when its lease ran out — goes back to the queue only while its attempts are
  // below this; else it fails as "worker-crashed" and never runs again. 0: no limit.
  int max_attempts = 0;
};

class JobStore {
 public:
  static constexpr int kAnyAttempt = 0;

  virtual ~JobStore() = default;

  struct SubmitOutcome {
    JobRecord job;
    bool created = false;   // false: an earlier job with the same idempotency key
    bool conflict = false;  // same key, different request: the caller answers 409
    bool queue_full = false;  // max_queued jobs were queued: nothing written (the caller answers 429)
    // Where the job's write stands in the store's commits: make_durable(commit_position) returns
    // once it is on disk (0 for a backend whose commits are durable when they return).
    std::uint64_t commit_position = 0;
  };
  // The request is stored canonically (nlohmann's dump sorts object keys), which is also what
  // an idempotency key's body is compared by. The job may not be on disk yet when this returns
  // (group commit): the caller makes it durable (make_durable) before it tells anyone the job
  // was accepted. With max_queued, the count of queued jobs is
  // checked in the same transaction as the insert, so concurrent submitters never take the
  // queue past it (a replay of an accepted key still returns its job).
  virtual SubmitOutcome submit(const std::string& kind, const nlohmann::json& request, int priority = 0,
                               std::optional<std::string> idempotency_key = {},
                               std::optional<std::size_t> max_queued = {}) = 0;

  // A job split into shards, in one transaction: the parent (kind, request)
  // and one job of the same kind per entry of `shards` (its request), in that order. The parent
  // stays queued but is not claimed until every shard has succeeded (then its run gets their
  // results, shard_results); a shard that fails or is cancelled fails the parent, and a parent
  // that fails or is cancelled cancels its shards that have not finished. Each shard counts
  // against max_queued.
  virtual SubmitOutcome submit_sharded(const std::string& kind, const nlohmann::json& request,
                                       const std::vector<nlohmann::json>& shards, int priority = 0,
                                       std::optional<std::string> idempotency_key = {},
                                       std::optional<std::size_t> max_queued = {}) = 0;
  // The stored results of a parent's shards in shard order; empty unless all have succeeded.
  virtual std::vector<std::string> shard_results(const std::string& parent_id) const = 0;

  // with_result=false skips the (possibly megabytes of) result so status polling stays cheap.
  virtual std::optional<JobRecord> get(const std::string& id, bool with_result = true) const = 0;
  // The stored JSON text of a job's result, to send as is without parsing megabytes. Throws
  // ResultCorrupt when its bytes fail their checksum (so do shard_results and, on its first
  // read, open_result's reader: it checks the whole result before handing out a byte).
  virtual std::optional<std::string> result_text(const std::string& id) const = 0;
  // Its size in bytes (nothing without a result), and a reader for streaming it.
  virtual std::optional<std::size_t> result_size(const std::string& id) const = 0;
  virtual std::unique_ptr<ResultReader> open_result(const std::string& id) const = 0;
  // Newest first, without results: the top-level jobs (shards left out), or with `parent` that
  // job's shards; with `before`, only jobs submitted before that one (the next page). `status`
  // filters by the status the job object shows (a parent whose shards have started is running).
  // Throws std::invalid_argument for a limit outside 1..1000 or an unknown status.
  virtual std::vector<JobRecord> list(std::optional<std::string> status = {},
                                      std::optional<std::string> kind = {}, int limit = 100,
                                      std::optional<std::string> parent = {},
                                      std::optional<std::string> before = {}) const = 0;

  // Takes the queued job of highest priority, earliest submitted among equals, marks it running
  // for this node with a new attempt and a lease. Nothing when the queue is empty. Safe to call
  // from several workers (and, on PostgreSQL, several nodes).
  virtual std::optional<JobRecord> claim_next() = 0;

  // Records progress (clamped to 0..1, never decreasing). False when the job is no longer
  // running, a cancel was requested (the job then ends cancelled) or `attempt` lost the job.
  virtual bool set_progress(const std::string& id, double progress, int attempt = kAnyAttempt) = 0;
  // Ends a running job; false (and nothing written) when it is not running any more or
  // `attempt` no longer holds it. A job whose cancel was requested ends cancelled and its result
  // or problem is dropped.
  virtual bool complete(const std::string& id, const nlohmann::json& result, int attempt = kAnyAttempt) = 0;
  virtual bool fail(const std::string& id, const nlohmann::json& problem, int attempt = kAnyAttempt) = 0;
  // complete() with the result already serialized (a worker process sends it as text); the
  // default parses it, a backend may store the text as is.
  virtual bool complete_text(const std::string& id, const std::string& result_json, int attempt = kAnyAttempt) {
    return complete(id, nlohmann::json::parse(result_json), attempt);
  }
  // complete_text() with the text read from `source` (a result a worker process sent, spooled
  // to a temporary file); the store may be asked again with the same source (a retry). The
  // default reads it into one string; SQLite writes it into the row in pieces, in the one
  // transaction that ends the job, never holding it whole.
  virtual bool complete_from(const std::string& id, ResultReader& source, int attempt = kAnyAttempt);

  // queued -> cancelled at once; running -> cancel_requested (see set_progress); finished
  // jobs are left alone. The job after the change (without result), nothing if unknown.
  virtual std::optional<JobRecord> cancel(const std::string& id) = 0;

  // running -> queued (progress 0) for a job a shutting-down worker gives back; false when it is
  // not running, `attempt` lost it, or it had a cancel request (then it ends cancelled).
  virtual bool requeue(const std::string& id, int attempt = kAnyAttempt) = 0;
  // requeue() that records why (JobRecord::requeued) and, with why.spare_attempt, does not count
  // the attempt towards max_attempts. Fenced like requeue.
  virtual bool requeue_for(const std::string& id, int attempt, const RequeueReason& why) = 0;
  // A DELETE arrived for this running job (the worker checks between progress writes).
  virtual bool cancel_requested(const std::string& id) const = 0;

  // Heartbeat: extends the leases of the claims this node's workers hold (a claim whose reply
  // was lost is not among them, so its lease runs out and it runs again); how many still held.
  virtual std::size_t renew_leases(const std::vector<JobLease>& held) = 0;
  // Jobs whose lease ran out (their node died or stalled) go back to the queue; how many.
  virtual std::size_t requeue_expired() = 0;

  virtual std::size_t queue_depth() const = 0;
  // (kind, status) -> jobs, for /metrics.
  virtual std::map<std::pair<std::string, std::string>, std::size_t> count_by_kind_and_status() const = 0;
  // Every status, including those with no jobs (so metrics show zeros).
  virtual std::map<std::string, std::size_t> count_by_status() const = 0;

  // Jobs of this node found running at open (cut off by a crash) and re-queued.
  virtual std::size_t requeued_at_open() const noexcept = 0;
  // Jobs of this node found running at open at StoreOptions::max_attempts, failed as poison.
  virtual std::size_t failed_at_open() const noexcept { return 0; }
  virtual int schema_version() const = 0;

  // This node's name (recorded by claims), the backend and whether it answers now.
  virtual const std::string& node() const noexcept = 0;
  virtual StoreHealth health() const = 0;
  // Changes announced by other nodes; called from the store's own thread (keep it quick). The
  // SQLite backend never calls it. unsubscribe waits for a call in progress, so the listener's
  // owner may go away after it.
  virtual std::size_t subscribe(std::function<void(const StoreEvent&)> listener) = 0;
  virtual void unsubscribe(std::size_t subscription) = 0;
  // Group commit. A submit's write is committed at once but may reach the disk later; this
  // returns once every write up to `commit_position` (SubmitOutcome::commit_position) is on
  // disk, with one flush for every write committed so far, so writers that wait together share
  // it. Every other write that a client is told about (a job's end, a cancel, a give-back) is
  // on disk when its call returns; the writes only this service relies on (claims, progress,
  // lease renewals) may be lost to a power cut, which leaves the job queued or running, as a
  // crash does (it then runs again). A no-op for a backend whose commits are durable
  // (PostgreSQL).
  virtual void make_durable(std::uint64_t commit_position) { (void)commit_position; }
  // The impulse-response / growth-function cache in the same database; limit_bytes bounds it.
  virtual std::unique_ptr<CacheStore> open_cache(std::int64_t limit_bytes) = 0;
};

// The store at `location`: "postgresql://…" or "postgres://…" opens the PostgreSQL backend,
// anything else ("sqlite:PATH" or a plain path) the SQLite file. Throws on an unusable store:
// DatabaseError (SQLite) or StoreUnavailable (PostgreSQL), each naming where and why.
std::unique_ptr<JobStore> open_job_store(const std::string& location, const StoreOptions& options = {});
bool is_postgresql_location(const std::string& location);

// A new job id: 32 hex digits, 128 bits from the kernel's CSPRNG (getrandom).
std::string random_job_id();

// "<hostname>-<pid>", the default node name.
std::string default_node_name();

// The current time as RFC 3339 UTC with milliseconds.
std::string utc_now_rfc3339();

// The five job statuses, and whether `status` is one of them.
const std::vector<std::string>& job_statuses();
bool is_job_status(const std::string& status);
// The checks of both backends' list(): limit in 1..1000, a known status; std::invalid_argument.
void check_list_arguments(int limit, const std::optional<std::string>& status);

}  // namespace aeroresp::server
