#pragma once
// The shared store backend: PostgreSQL through libpq, so any number of
// aeroresp-server nodes share one queue, one result store and one cache (docs/scale-out.md).
//
// - Claims: UPDATE … WHERE seq = (SELECT … WHERE status = 'queued' ORDER BY priority DESC, seq
//   LIMIT 1 FOR UPDATE SKIP LOCKED), so concurrent claimers on every node take distinct jobs
//   without waiting on each other. A claim records the node, attempts + 1 (the fencing token)
//   and lease_expires_at on the database's clock (no clock skew between nodes matters).
// - Fencing: every write of a running job names its attempt; a node whose lease was lost finds
//   no row to change, so it can never overwrite the later attempt's result.
// - Wake-ups: writes NOTIFY the channel aeroresp_<schema> in the same statement ('q' a job is
//   queued, 'c:ID' progress, 'e:ID' an end, 'k:ID' a cancel request, 'x' the cache cleared); a
//   listener thread on a connection of its own turns them into StoreEvents.
// - Node identity: the listener's connection holds a session advisory lock on the node name,
//   so a second process with the same --node is refused (the lock goes with the connection).
//   Jobs a previous process of this node left running are re-queued at open.
// - Outages: a lost connection is StoreUnavailable; the pool and the listener reconnect with
//   backoff by themselves.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/store/job_store.hpp"
#include "server/store/postgresql/pg_connection.hpp"

namespace aeroresp::server {

class PgJobStore final : public JobStore {
 public:
  // Connects, applies pending migrations (under an advisory lock, so nodes starting together
  // migrate once), takes the node's lock and starts the listener. Throws StoreUnavailable
  // (cannot connect), std::invalid_argument (a malformed URL) or std::runtime_error (the node
  // name is taken, or the schema is newer than this build).
  PgJobStore(const std::string& url, const StoreOptions& options = {});
  ~PgJobStore() override;
  PgJobStore(const PgJobStore&) = delete;
  PgJobStore& operator=(const PgJobStore&) = delete;

  // max_queued is checked by a count before the insert, not in its transaction: concurrent
  // submitters (of several nodes) can pass it by a few (the SQLite store's check is exact).
  SubmitOutcome submit(const std::string& kind, const nlohmann::json& request, int priority = 0,
                       std::optional<std::string> idempotency_key = {},
                       std::optional<std::size_t> max_queued = {}) override;
  SubmitOutcome submit_sharded(const std::string& kind, const nlohmann::json& request,
                               const std::vector<nlohmann::json>& shards, int priority = 0,
                               std::optional<std::string> idempotency_key = {},
                               std::optional<std::size_t> max_queued = {}) override;
  std::vector<std::string> shard_results(const std::string& parent_id) const override;
  std::optional<JobRecord> get(const std::string& id, bool with_result = true) const override;
  std::optional<std::string> result_text(const std::string& id) const override;
  std::optional<std::size_t> result_size(const std::string& id) const override;
  std::unique_ptr<ResultReader> open_result(const std::string& id) const override;
  std::vector<JobRecord> list(std::optional<std::string> status = {}, std::optional<std::string> kind = {},
                              int limit = 100, std::optional<std::string> parent = {},
                              std::optional<std::string> before = {}) const override;

  std::optional<JobRecord> claim_next() override;
  bool set_progress(const std::string& id, double progress, int attempt = kAnyAttempt) override;
  bool complete(const std::string& id, const nlohmann::json& result, int attempt = kAnyAttempt) override;
  bool complete_text(const std::string& id, const std::string& result_json, int attempt = kAnyAttempt) override;
  bool complete_from(const std::string& id, ResultReader& source, int attempt = kAnyAttempt) override;
  bool fail(const std::string& id, const nlohmann::json& problem, int attempt = kAnyAttempt) override;
  std::optional<JobRecord> cancel(const std::string& id) override;
  bool requeue(const std::string& id, int attempt = kAnyAttempt) override;
  bool requeue_for(const std::string& id, int attempt, const RequeueReason& why) override;
  bool cancel_requested(const std::string& id) const override;

  std::size_t renew_leases(const std::vector<JobLease>& held) override;
  std::size_t requeue_expired() override;

  std::size_t queue_depth() const override;
  std::map<std::pair<std::string, std::string>, std::size_t> count_by_kind_and_status() const override;
  std::map<std::string, std::size_t> count_by_status() const override;

  std::size_t requeued_at_open() const noexcept override { return requeued_at_open_; }
  std::size_t failed_at_open() const noexcept override { return failed_at_open_; }
  int schema_version() const override;

  const std::string& node() const noexcept override { return node_; }
  StoreHealth health() const override;
  std::size_t subscribe(std::function<void(const StoreEvent&)> listener) override;
  void unsubscribe(std::size_t subscription) override;
  std::unique_ptr<CacheStore> open_cache(std::int64_t limit_bytes) override;

  PgPool& pool() noexcept { return pool_; }
  // Sends a notification on the store's channel (the cache announces a clear with 'x').
  void notify(const std::string& payload);
  // "aeroresp_<schema>": the LISTEN/NOTIFY channel of this schema's nodes.
  const std::string& channel() const noexcept { return channel_; }

 private:
  void migrate();
  std::size_t recover_interrupted();
  // The poison rule: the running jobs matching `where` (with `params`) that have had
  // max_attempts_ attempts fail as worker-crashed instead of going back to the queue.
  std::size_t fail_poison(const std::string& where, const std::vector<PgParam>& params, const std::string& cause);
  std::optional<JobRecord> load(const std::string& id, bool with_result) const;
  // Carries the end of shards to their parents and back (job_store.hpp).
  void settle_shards();
  bool finish(const std::string& id, const char* status, const char* column, const std::string& text,
              int attempt);
  bool end_if_cancel_requested(const std::string& id, int attempt);
  std::unique_ptr<PgConnection> open_listener();  // LISTEN and the node lock
  void listen_loop();
  void dispatch(const StoreEvent& event);
  void on_notification(const std::string& payload);

  std::string location_;  // host, port, database: for messages (no password)
  std::string node_;
  std::string channel_;
  std::chrono::milliseconds lease_;
  mutable PgPool pool_;
  std::size_t requeued_at_open_ = 0;
  std::size_t failed_at_open_ = 0;
  int max_attempts_ = 0;  // 0: no limit

  std::unique_ptr<PgConnection> listener_connection_;  // used by the listener thread only
  std::thread listener_;
  int wake_fd_ = -1;  // eventfd: stops the listener's poll
  std::atomic<bool> stopping_{false};
  std::atomic<bool> listening_{false};

  std::mutex listeners_mutex_;  // held while a listener runs, so unsubscribe waits for it
  std::map<std::size_t, std::function<void(const StoreEvent&)>> listeners_;
  std::size_t next_subscription_ = 1;

  // Cancel requests seen (by NOTIFY or a query) per running job, so the check between progress
  // writes does not cost a round trip each time.
  mutable std::mutex cancel_mutex_;
  mutable std::map<std::string, std::pair<std::chrono::steady_clock::time_point, bool>> cancel_seen_;
};

}  // namespace aeroresp::server
