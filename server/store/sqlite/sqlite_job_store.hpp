#pragma once
// The embedded store backend: one SQLite file in WAL mode, one connection whose writes
// are serialized by a mutex, every multi-statement change in a BEGIN IMMEDIATE transaction.
// Commits are group commits (synchronous=NORMAL and an explicit flush of the write-ahead log,
// JobStore::make_durable): a job's end, a cancel and a give-back are flushed before their call
// returns, a submit before the service acknowledges it, and one flush covers every write
// committed before it; claims, progress and leases are not flushed on their own. So a job the
// API has accepted is on disk before the reply, with one flush per job where synchronous=FULL
// took one per write (five or more for a job that reports progress). One process owns
// the file: a job found 'running' when the store opens was cut off by a crash and goes back to
// the queue. Leases and attempts are recorded as on PostgreSQL (server/store/job_store.hpp), with the
// process's clock.

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "server/store/job_store.hpp"
#include "server/store/sqlite/sqlite_database.hpp"

namespace aeroresp::server {

// SQLite incremental blob I/O on a read connection of its own.
class SqliteResultReader final : public ResultReader {
 public:
  SqliteResultReader(const std::string& database_path, std::int64_t rowid);
  ~SqliteResultReader() override;
  SqliteResultReader(const SqliteResultReader&) = delete;
  SqliteResultReader& operator=(const SqliteResultReader&) = delete;
  std::size_t size() const noexcept override { return size_; }
  bool read(std::size_t offset, char* out, std::size_t n) override;

 private:
  Database db_;
  sqlite3_blob* blob_ = nullptr;
  std::size_t size_ = 0;
};

class SqliteJobStore final : public JobStore {
 public:
  // Opens or creates the file, applies pending schema migrations and re-queues jobs left
  // 'running' by a previous process. Throws DatabaseError when the file is unusable.
  explicit SqliteJobStore(const std::string& path, const StoreOptions& options = {});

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
  bool fail(const std::string& id, const nlohmann::json& problem, int attempt = kAnyAttempt) override;
  bool complete_text(const std::string& id, const std::string& result_json, int attempt = kAnyAttempt) override;
  bool complete_from(const std::string& id, ResultReader& source, int attempt = kAnyAttempt) override;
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
  std::size_t subscribe(std::function<void(const StoreEvent&)>) override { return 0; }
  void unsubscribe(std::size_t) override {}
  std::unique_ptr<CacheStore> open_cache(std::int64_t limit_bytes) override;
  void make_durable(std::uint64_t commit_position) override;

  // For health checks and tests; take the store's lock.
  std::string journal_mode() const;
  // Group commit, for tests: flushes of the write-ahead log so far, and whether every write up to
  // a SubmitOutcome::commit_position has been flushed.
  std::uint64_t log_flushes() const;
  bool is_durable(std::uint64_t commit_position) const;
  std::string integrity_check() const;
  const std::string& path() const noexcept { return db_.path(); }

 private:
  void migrate();
  std::size_t recover_interrupted();
  std::optional<JobRecord> load(const std::string& id, bool with_result) const;
  bool finish(const std::string& id, const char* status, const char* column, const std::string& text, int attempt);
  bool finish_locked(const std::string& id, const char* status, const char* column, const std::string& text, int attempt);
  // Fails as poison the running jobs that match `where` (SQL on jobs) and have used their
  // attempts; called in the transactions of recover_interrupted and requeue_expired.
  std::size_t fail_poison(const std::string& where, std::int64_t now_ms, const std::string& cause);
  SubmitOutcome insert_jobs(const std::string& kind, const nlohmann::json& request, const std::vector<nlohmann::json>* shards,
                            int priority, std::optional<std::string> idempotency_key, std::optional<std::size_t> max_queued);
  // Carries the end of shards to their parents and back (job_store.hpp); inside a transaction.
  void settle_shards();
  bool end_if_cancel_requested(const std::string& id, int attempt);
  std::string new_id();
  struct FileIdentity {
    bool exists = false;
    dev_t device = 0;
    ino_t inode = 0;
  };
  static FileIdentity file_identity(const std::string& path);
  // Throws StoreReplaced when the file (or its WAL) is no longer the one opened; under mutex_.
  void check_identity();
  // Group commit, under mutex_: the connection's count of changed rows so far (every commit a
  // position in it), and a flush of the write-ahead log when a change is not yet flushed.
  std::uint64_t commit_position() const;
  void flush_log();

  mutable std::mutex mutex_;  // one connection, used by one thread at a time
  mutable Database db_;
  std::string node_;
  std::chrono::milliseconds lease_;
  int max_attempts_ = 0;
  std::size_t requeued_at_open_ = 0;
  std::size_t failed_at_open_ = 0;
  FileIdentity file_identity_, wal_identity_;
  std::string replaced_;  // why writes are refused; empty while the file is the one opened
  std::uint64_t flushed_ = 0;  // commit_position() at the last flush of the log
  std::uint64_t flushes_ = 0;
};

}  // namespace aeroresp::server
