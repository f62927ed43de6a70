#include "server/store/sqlite/sqlite_job_store.hpp"

#include <sqlite3.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "server/store/sqlite/sqlite_result_cache.hpp"
#include "server/store/stored_checksum.hpp"
#include "server/worker/worker_problems.hpp"

namespace aeroresp::server {

namespace {

// The jobs table's columns written once for v1 and for v6's rebuild (which keeps every column
// and moves result last): those up to request, and those v1 has after result.
#define AERORESP_JOBS_COLUMNS_TO_REQUEST \
  "  seq              INTEGER PRIMARY KEY AUTOINCREMENT,\n" \
  "  id               TEXT    NOT NULL UNIQUE,\n" \
  "  kind             TEXT    NOT NULL,\n" \
  "  status           TEXT    NOT NULL\n" \
  "                   CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),\n" \
  "  progress         REAL    NOT NULL DEFAULT 0 CHECK (progress >= 0 AND progress <= 1),\n" \
  "  priority         INTEGER NOT NULL DEFAULT 0,\n" \
  "  submitted_at     TEXT    NOT NULL,\n" \
  "  started_at       TEXT,\n" \
  "  finished_at      TEXT,\n" \
  "  request          TEXT    NOT NULL,\n"
#define AERORESP_JOBS_COLUMNS_AFTER_RESULT \
  "  error            TEXT,\n" \
  "  idempotency_key  TEXT,\n" \
  "  attempts         INTEGER NOT NULL DEFAULT 0,\n" \
  "  cancel_requested INTEGER NOT NULL DEFAULT 0"
// The queue's and the idempotency key's indexes (v1, again after v6's rebuild); the leases'
// (v3) and the shards' (v4).
#define AERORESP_JOBS_QUEUE_INDEXES \
  "CREATE INDEX jobs_queue ON jobs (status, priority DESC, seq);\n" \
  "CREATE UNIQUE INDEX jobs_idempotency_key ON jobs (idempotency_key)\n" \
  "  WHERE idempotency_key IS NOT NULL;\n"
#define AERORESP_JOBS_LEASE_INDEX "CREATE INDEX jobs_leases ON jobs (lease_expires_ms) WHERE status = 'running';\n"
#define AERORESP_JOBS_SHARD_INDEXES \
  "CREATE INDEX jobs_parent ON jobs (parent, shard) WHERE parent IS NOT NULL;\n" \
  "CREATE INDEX jobs_sharded ON jobs (status) WHERE shards_total > 0;\n"

// Schema migrations, in order: entry i takes the database from version i to i + 1. Append new
// ones; never change what a released one does (files in the field are already past it).
constexpr std::array<const char*, 6> kMigrations = {
    // v1. seq is AUTOINCREMENT so it never repeats: it is the submission order. The queue
    // index matches claim_next's ORDER BY exactly, so claiming is an index seek.
    "CREATE TABLE jobs (\n" AERORESP_JOBS_COLUMNS_TO_REQUEST
    "  result           TEXT,\n" AERORESP_JOBS_COLUMNS_AFTER_RESULT "\n"
    ");\n" AERORESP_JOBS_QUEUE_INDEXES,
    // v2. The impulse-response / growth-function cache (server/store/result_cache.*): key is the
    // kind and a hash of the canonical material, which is kept to rule out collisions; last_used
    // (ms since the epoch) orders the least-recently-used eviction.
    R"sql(
CREATE TABLE cache_entries (
  key        TEXT    PRIMARY KEY,
  kind       TEXT    NOT NULL,
  material   TEXT    NOT NULL,
  bytes      BLOB    NOT NULL,
  size       INTEGER NOT NULL,
  created_at TEXT    NOT NULL,
  last_used  INTEGER NOT NULL,
  hits       INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX cache_entries_lru ON cache_entries (last_used);
)sql",
    // v3. Claims record the node and a lease expiry (ms since the epoch); attempts is
    // the fencing token of the claim's writes.
    "ALTER TABLE jobs ADD COLUMN node TEXT;\n"
    "ALTER TABLE jobs ADD COLUMN lease_expires_ms INTEGER;\n" AERORESP_JOBS_LEASE_INDEX,
    // v4. Shards: a parent counts its shards and those not yet succeeded
    // (claimable at 0); a shard names its parent and its index.
    "ALTER TABLE jobs ADD COLUMN parent TEXT;\n"
    "ALTER TABLE jobs ADD COLUMN shard INTEGER;\n"
    "ALTER TABLE jobs ADD COLUMN shards_total INTEGER NOT NULL DEFAULT 0;\n"
    "ALTER TABLE jobs ADD COLUMN shards_pending INTEGER NOT NULL DEFAULT 0;\n" AERORESP_JOBS_SHARD_INDEXES,
    // v5. Stored bytes carry a checksum checked on every read (server/store/stored_checksum.hpp; NULL
    // for results written before); why a job last went back to the queue; attempts that do not
    // count towards --max-attempts (a result that met a full disk).
    R"sql(
ALTER TABLE jobs ADD COLUMN result_checksum TEXT;
ALTER TABLE jobs ADD COLUMN requeued TEXT;
ALTER TABLE jobs ADD COLUMN spared_attempts INTEGER NOT NULL DEFAULT 0;
ALTER TABLE cache_entries ADD COLUMN checksum TEXT;
)sql",
    // v6. The table rebuilt with result as the last column of its rows: a result is written
    // as zeroblob(size) and then in pieces through a blob handle (complete_from), and SQLite
    // keeps a zeroblob unmaterialized only when no column after it holds data, so anywhere else
    // the row's record would be built in memory at the result's full size. Columns added later
    // must come through a rebuild like this one, never ALTER TABLE ADD COLUMN (which appends).
    "CREATE TABLE jobs_v6 (\n" AERORESP_JOBS_COLUMNS_TO_REQUEST AERORESP_JOBS_COLUMNS_AFTER_RESULT ",\n"
    R"sql(  node             TEXT,
  lease_expires_ms INTEGER,
  parent           TEXT,
  shard            INTEGER,
  shards_total     INTEGER NOT NULL DEFAULT 0,
  shards_pending   INTEGER NOT NULL DEFAULT 0,
  result_checksum  TEXT,
  requeued         TEXT,
  spared_attempts  INTEGER NOT NULL DEFAULT 0,
  result           TEXT
);
INSERT INTO jobs_v6 (seq, id, kind, status, progress, priority, submitted_at, started_at, finished_at, request,
                     error, idempotency_key, attempts, cancel_requested, node, lease_expires_ms, parent, shard,
                     shards_total, shards_pending, result_checksum, requeued, spared_attempts, result)
  SELECT seq, id, kind, status, progress, priority, submitted_at, started_at, finished_at, request,
         error, idempotency_key, attempts, cancel_requested, node, lease_expires_ms, parent, shard,
         shards_total, shards_pending, result_checksum, requeued, spared_attempts, result FROM jobs;
DROP TABLE jobs;
ALTER TABLE jobs_v6 RENAME TO jobs;
)sql" AERORESP_JOBS_QUEUE_INDEXES AERORESP_JOBS_LEASE_INDEX AERORESP_JOBS_SHARD_INDEXES,
};

#undef AERORESP_JOBS_COLUMNS_TO_REQUEST
#undef AERORESP_JOBS_COLUMNS_AFTER_RESULT
#undef AERORESP_JOBS_QUEUE_INDEXES
#undef AERORESP_JOBS_LEASE_INDEX
#undef AERORESP_JOBS_SHARD_INDEXES

// Column list shared by every read; result is last so a cheap read can replace it by NULL.
constexpr const char* kColumns =
    "id, kind, status, progress, submitted_at, started_at, finished_at, priority, request, "
    "idempotency_key, attempts, cancel_requested, error, node, parent, shard, shards_total, shards_pending, "
    "requeued, spared_attempts";

// A parent's view of its shards (JobRecord::shards_started_at, shards_progress), after the result.
constexpr const char* kShardViewColumns =
    ", CASE WHEN shards_total > 0 THEN (SELECT MIN(s.started_at) FROM jobs AS s WHERE s.parent = jobs.id) END"
    ", CASE WHEN shards_total > 0 THEN (SELECT SUM(CASE WHEN s.status = 'succeeded' THEN 1.0 ELSE s.progress END) "
    "                                   FROM jobs AS s WHERE s.parent = jobs.id) END";

// The status the job object shows (JobRecord::shown_status) as a condition on a row of jobs.
constexpr const char* kParentStartedSql =
    "(shards_total > 0 AND EXISTS (SELECT 1 FROM jobs AS s WHERE s.parent = jobs.id AND s.started_at IS NOT NULL))";

std::string select_sql(bool with_result, const std::string& rest) {
  return std::string("SELECT ") + kColumns + (with_result ? ", result" : ", NULL") + kShardViewColumns +
         " FROM jobs " + rest;
}

JobRecord read_record(const Statement& row) {
  JobRecord job;
  job.id = row.column_text(0);
  job.kind = row.column_text(1);
  job.status = row.column_text(2);
  job.progress = row.column_double(3);
  job.submitted_at = row.column_text(4);
  job.started_at = row.column_text(5);
  job.finished_at = row.column_text(6);
  job.priority = static_cast<int>(row.column_int64(7));
  job.request = nlohmann::json::parse(row.column_text(8));
  if (!row.is_null(9)) job.idempotency_key = row.column_text(9);
  job.attempts = static_cast<int>(row.column_int64(10));
  job.cancel_requested = row.column_int64(11) != 0;
  if (!row.is_null(12)) job.error = nlohmann::json::parse(row.column_text(12));
  job.node = row.column_text(13);
  job.parent = row.column_text(14);
  job.shard = row.is_null(15) ? -1 : static_cast<int>(row.column_int64(15));
  job.shards_total = static_cast<int>(row.column_int64(16));
  job.shards_done = job.shards_total - static_cast<int>(row.column_int64(17));
  if (!row.is_null(18)) job.requeued = nlohmann::json::parse(row.column_text(18));
  job.spared_attempts = static_cast<int>(row.column_int64(19));
  if (!row.is_null(20)) job.result = nlohmann::json::parse(row.column_text(20));
  if (!row.is_null(21)) job.shards_started_at = row.column_text(21);
  if (!row.is_null(22)) job.shards_progress = row.column_double(22);
  return job;
}

std::int64_t now_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

SqliteJobStore::SqliteJobStore(const std::string& path, const StoreOptions& options)
    : db_(path),
      node_(options.node.empty() ? default_node_name() : options.node),
      lease_(options.lease),
      max_attempts_(options.max_attempts) {
  std::lock_guard lock(mutex_);
  migrate();
  requeued_at_open_ = recover_interrupted();
  file_identity_ = file_identity(db_.path());
  wal_identity_ = file_identity(db_.path() + "-wal");
  // From here on commits do not flush the log themselves: flush_log does, once for all that
  // came before it (group commit). Migrations and the recovery above were flushed (FULL).
  db_.exec("PRAGMA synchronous=NORMAL");
  flushed_ = commit_position();
  db_.keep_prepared_statements();  // after the migrations: the schema is final
}

std::uint64_t SqliteJobStore::commit_position() const {
  return static_cast<std::uint64_t>(sqlite3_total_changes64(db_.handle()));
}

void SqliteJobStore::flush_log() {
  // Under mutex_, so no commit runs meanwhile: everything counted by commit_position() is in
  // the log, and the flush makes it durable as synchronous=FULL's flush at each commit would.
  const std::uint64_t position = commit_position();
  if (flushed_ >= position) return;
  // The connection's own handle of the write-ahead log: its VFS flush (fdatasync, and the
  // directory once after the log was created).
  sqlite3_file* log = nullptr;
  int rc = sqlite3_file_control(db_.handle(), "main", SQLITE_FCNTL_JOURNAL_POINTER, &log);
  if (rc != SQLITE_OK || log == nullptr || log->pMethods == nullptr) {
    db_.throw_error(rc != SQLITE_OK ? rc : SQLITE_IOERR_FSYNC, "find the write-ahead log to flush it");
  }
  rc = log->pMethods->xSync(log, SQLITE_SYNC_NORMAL);
  if (rc != SQLITE_OK) db_.throw_error(rc, "flush the write-ahead log");
  flushed_ = position;
  ++flushes_;
}

std::uint64_t SqliteJobStore::log_flushes() const {
  std::lock_guard lock(mutex_);
  return flushes_;
}

bool SqliteJobStore::is_durable(std::uint64_t position) const {
  std::lock_guard lock(mutex_);
  return flushed_ >= position;
}

void SqliteJobStore::make_durable(std::uint64_t position) {
  std::lock_guard lock(mutex_);
  if (flushed_ >= position) return;  // a flush since (a job's end, another submit) covered it
  flush_log();
}

SqliteJobStore::FileIdentity SqliteJobStore::file_identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {true, st.st_dev, st.st_ino};
}

void SqliteJobStore::check_identity() {
  // Under mutex_. SQLite keeps writing to a file that was deleted or renamed away, and to a WAL
  // that was deleted: those writes would be lost at the next start. Two stat calls per write.
  if (replaced_.empty()) {
    const FileIdentity now = file_identity(db_.path());
    if (!now.exists) {
      replaced_ = "the database file " + db_.path() + " was deleted while the server ran";
    } else if (now.device != file_identity_.device || now.inode != file_identity_.inode) {
      replaced_ = "the database file " + db_.path() + " was replaced by another file while the server ran";
    } else {
      const FileIdentity wal = file_identity(db_.path() + "-wal");
      if (wal_identity_.exists && (!wal.exists || wal.device != wal_identity_.device || wal.inode != wal_identity_.inode)) {
        replaced_ = "the write-ahead log " + db_.path() + "-wal was deleted or replaced while the server ran";
      } else if (!wal_identity_.exists && wal.exists) {
        wal_identity_ = wal;  // created by the first write
      }
    }
  }
  if (!replaced_.empty()) {
    throw StoreReplaced(replaced_ + "; writes are refused so that nothing more is lost: restart the server");
  }
}

void SqliteJobStore::migrate() {
  Transaction transaction(db_);
  db_.exec("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)");
  // The read is finished before any migration runs: a statement still open on the connection
  // would lock v6's DROP TABLE.
  const auto version = [this] {
    Statement current(db_, "SELECT COALESCE(MAX(version), 0) FROM schema_version");
    current.step();
    return static_cast<std::size_t>(current.column_int64(0));
  }();
  if (version > kMigrations.size()) {
    // A newer build has written this file; running old code on it could corrupt it.
    throw DatabaseError(SQLITE_ERROR, "database '" + db_.path() + "' has schema version " +
                               std::to_string(version) + ", newer than this build's " +
                               std::to_string(kMigrations.size()));
  }
  for (std::size_t v = version; v < kMigrations.size(); ++v) {
    db_.exec(kMigrations[v]);
    Statement record(db_, "INSERT INTO schema_version (version) VALUES (?)");
    record.bind(1, static_cast<std::int64_t>(v + 1)).run();
  }
  transaction.commit();
}

std::size_t SqliteJobStore::recover_interrupted() {
  // No worker survives the process, so 'running' here means cut off by a crash. Its attempt
  // is already counted; the job keeps its seq and so its place in the queue. One that has used
  // its attempts may be what brought the server down: poison, failed, never run again.
  Transaction transaction(db_);
  Statement cancelled(db_,
                      "UPDATE jobs SET status = 'cancelled', finished_at = ? "
                      "WHERE status = 'running' AND cancel_requested = 1");
  cancelled.bind(1, utc_now_rfc3339()).run();
  failed_at_open_ = fail_poison("status = 'running'", 0, "the end of the server process while it ran");
  Statement requeue(db_,
                    "UPDATE jobs SET status = 'queued', progress = 0, started_at = NULL, lease_expires_ms = NULL "
                    "WHERE status = 'running'");
  requeue.run();
  const auto count = static_cast<std::size_t>(db_.changes());
  settle_shards();
  transaction.commit();
  return count;
}

std::string SqliteJobStore::new_id() { return random_job_id(); }

std::optional<JobRecord> SqliteJobStore::load(const std::string& id, bool with_result) const {
  Statement query(db_, select_sql(with_result, "WHERE id = ?"));
  query.bind(1, id);
  if (!query.step()) return std::nullopt;
  return read_record(query);
}

JobStore::SubmitOutcome SqliteJobStore::submit(const std::string& kind, const nlohmann::json& request,
                                         int priority,
                                         std::optional<std::string> idempotency_key,
                                         std::optional<std::size_t> max_queued) {
  return insert_jobs(kind, request, nullptr, priority, std::move(idempotency_key), max_queued);
}

JobStore::SubmitOutcome SqliteJobStore::submit_sharded(const std::string& kind, const nlohmann::json& request,
                                                 const std::vector<nlohmann::json>& shards, int priority,
                                                 std::optional<std::string> idempotency_key,
                                                 std::optional<std::size_t> max_queued) {
  return insert_jobs(kind, request, &shards, priority, std::move(idempotency_key), max_queued);
}

JobStore::SubmitOutcome SqliteJobStore::insert_jobs(const std::string& kind, const nlohmann::json& request,
                                              const std::vector<nlohmann::json>* shards, int priority,
                                              std::optional<std::string> idempotency_key,
                                              std::optional<std::size_t> max_queued) {
  const std::string canonical = request.dump();
  const std::size_t count = shards == nullptr ? 0 : shards->size();
  std::lock_guard lock(mutex_);
  check_identity();
  // One transaction: the key lookup and the inserts cannot be split by another submit.
  Transaction transaction(db_);
  SubmitOutcome outcome;
  if (idempotency_key) {
    Statement existing(db_, "SELECT id, kind, request FROM jobs WHERE idempotency_key = ?");
    existing.bind(1, *idempotency_key);
    if (existing.step()) {
      outcome.conflict = existing.column_text(1) != kind || existing.column_text(2) != canonical;
      outcome.job = *load(existing.column_text(0), false);
      // The earlier submit may not be flushed yet (a concurrent one): this reply waits for it too.
      outcome.commit_position = commit_position();
      return outcome;  // nothing written: the transaction rolls back
    }
  }
  if (max_queued) {
    Statement queued(db_, "SELECT COUNT(*) FROM jobs WHERE status = 'queued'");
    if (queued.step() && static_cast<std::size_t>(queued.column_int64(0)) + count >= *max_queued) {
      outcome.queue_full = true;
      return outcome;  // nothing written
    }
  }
  const std::string id = new_id();
  const std::string now = utc_now_rfc3339();
  Statement insert(db_,
                   "INSERT INTO jobs (id, kind, status, priority, submitted_at, request, "
                   "idempotency_key, shards_total, shards_pending) VALUES (?, ?, 'queued', ?, ?, ?, ?, ?7, ?7)");
  insert.bind(1, id).bind(2, kind).bind(3, priority).bind(4, now).bind(5, canonical);
  if (idempotency_key) {
    insert.bind(6, *idempotency_key);
  } else {
    insert.bind_null(6);
  }
  insert.bind(7, static_cast<std::int64_t>(count));
  insert.run();
  for (std::size_t i = 0; i < count; ++i) {
    Statement shard(db_,
                    "INSERT INTO jobs (id, kind, status, priority, submitted_at, request, parent, shard) "
                    "VALUES (?, ?, 'queued', ?, ?, ?, ?, ?)");
    shard.bind(1, new_id()).bind(2, kind).bind(3, priority).bind(4, now).bind(5, (*shards)[i].dump()).bind(6, id);
    shard.bind(7, static_cast<std::int64_t>(i)).run();
  }
  outcome.job = *load(id, false);
  outcome.created = true;
  transaction.commit();
  outcome.commit_position = commit_position();  // flushed by make_durable before the reply
  return outcome;
}

std::vector<std::string> SqliteJobStore::shard_results(const std::string& parent_id) const {
  std::lock_guard lock(mutex_);
  Statement query(db_, "SELECT status, result, result_checksum, id FROM jobs WHERE parent = ? ORDER BY shard");
  query.bind(1, parent_id);
  std::vector<std::string> results;
  while (query.step()) {
    if (query.column_text(0) != "succeeded" || query.is_null(1)) return {};
    results.push_back(query.column_text(1));
    if (!query.is_null(2)) verify_stored_result(query.column_text(3), results.back(), query.column_text(2));
  }
  return results;
}

void SqliteJobStore::settle_shards() {
  const std::string now = utc_now_rfc3339();
  // A parent waiting for its shards counts those not yet succeeded (claimable at 0).
  db_.exec("UPDATE jobs SET shards_pending = (SELECT COUNT(*) FROM jobs AS s "
           "                                  WHERE s.parent = jobs.id AND s.status <> 'succeeded') "
           "WHERE shards_total > 0 AND status = 'queued'");
  // A shard that failed or was cancelled fails its parent, with the first failed shard's problem.
  Statement parents(db_,
                    "UPDATE jobs SET status = 'failed', finished_at = ?1, lease_expires_ms = NULL, "
                    "  error = COALESCE((SELECT s.error FROM jobs AS s WHERE s.parent = jobs.id AND s.status = 'failed' "
                    "                    ORDER BY s.shard LIMIT 1), ?2) "
                    "WHERE shards_total > 0 AND status IN ('queued', 'running') AND EXISTS "
                    "  (SELECT 1 FROM jobs AS s WHERE s.parent = jobs.id AND s.status IN ('failed', 'cancelled'))");
  parents.bind(1, now).bind(2, shard_cancelled_problem().dump()).run();
  // A parent that ended unfinished ends its shards: queued ones now, running ones at their next step.
  Statement queued(db_,
                   "UPDATE jobs SET status = 'cancelled', finished_at = ? WHERE status = 'queued' AND parent IN "
                   "(SELECT id FROM jobs WHERE shards_total > 0 AND status IN ('failed', 'cancelled'))");
  queued.bind(1, now).run();
  db_.exec("UPDATE jobs SET cancel_requested = 1 WHERE status = 'running' AND cancel_requested = 0 AND parent IN "
           "(SELECT id FROM jobs WHERE shards_total > 0 AND status IN ('failed', 'cancelled'))");
}

std::optional<JobRecord> SqliteJobStore::get(const std::string& id, bool with_result) const {
  std::lock_guard lock(mutex_);
  return load(id, with_result);
}

std::optional<std::string> SqliteJobStore::result_text(const std::string& id) const {
  std::lock_guard lock(mutex_);
  Statement query(db_, "SELECT result, result_checksum FROM jobs WHERE id = ?");
  query.bind(1, id);
  if (!query.step() || query.is_null(0)) return std::nullopt;
  std::string text = query.column_text(0);
  if (!query.is_null(1)) verify_stored_result(id, text, query.column_text(1));
  return text;
}

std::vector<JobRecord> SqliteJobStore::list(std::optional<std::string> status, std::optional<std::string> kind,
                                            int limit, std::optional<std::string> parent,
                                            std::optional<std::string> before) const {
  check_list_arguments(limit, status);
  // The shown status: a parent whose shards have started is running, not queued.
  std::string status_sql = "(?1 IS NULL OR status = ?1)";
  if (status == "running") status_sql = std::string("(status = 'running' OR (status = 'queued' AND ") + kParentStartedSql + "))";
  if (status == "queued") status_sql = std::string("(status = 'queued' AND NOT ") + kParentStartedSql + ")";
  std::lock_guard lock(mutex_);
  Statement query(db_, select_sql(false, "WHERE " + status_sql +
                                             " AND (?2 IS NULL OR kind = ?2) "
                                             "AND (CASE WHEN ?4 IS NULL THEN parent IS NULL ELSE parent = ?4 END) "
                                             "AND (?5 IS NULL OR seq < (SELECT b.seq FROM jobs AS b WHERE b.id = ?5)) "
                                             "ORDER BY seq DESC LIMIT ?3"));
  status && status_sql.find("?1") != std::string::npos ? query.bind(1, *status) : query.bind_null(1);
  kind ? query.bind(2, *kind) : query.bind_null(2);
  query.bind(3, limit);
  parent ? query.bind(4, *parent) : query.bind_null(4);
  before ? query.bind(5, *before) : query.bind_null(5);
  std::vector<JobRecord> jobs;
  while (query.step()) jobs.push_back(read_record(query));
  return jobs;
}

std::optional<JobRecord> SqliteJobStore::claim_next() {
  std::lock_guard lock(mutex_);
  check_identity();
  Transaction transaction(db_);
  Statement claim(db_,
                  "UPDATE jobs SET status = 'running', started_at = ?, attempts = attempts + 1, "
                  "                node = ?, lease_expires_ms = ? "
                  "WHERE seq = (SELECT seq FROM jobs WHERE status = 'queued' AND shards_pending = 0 "
                  "             ORDER BY priority DESC, seq LIMIT 1) "
                  "RETURNING id");
  claim.bind(1, utc_now_rfc3339()).bind(2, node_).bind(3, now_ms() + lease_.count());
  if (!claim.step()) return std::nullopt;
  const std::string id = claim.column_text(0);
  claim.run();  // the update is complete only once the statement is done
  auto job = load(id, false);
  transaction.commit();
  return job;
}

bool SqliteJobStore::end_if_cancel_requested(const std::string& id, int attempt) {
  Statement end(db_,
                "UPDATE jobs SET status = 'cancelled', finished_at = ?, lease_expires_ms = NULL "
                "WHERE id = ? AND status = 'running' AND cancel_requested = 1 AND (?3 = 0 OR attempts = ?3)");
  end.bind(1, utc_now_rfc3339()).bind(2, id).bind(3, attempt).run();
  return db_.changes() > 0;
}

bool SqliteJobStore::set_progress(const std::string& id, double progress, int attempt) {
  if (std::isnan(progress)) throw std::invalid_argument("progress is NaN");
  progress = std::clamp(progress, 0.0, 1.0);
  std::lock_guard lock(mutex_);
  check_identity();
  Statement update(db_,
                   "UPDATE jobs SET progress = MAX(progress, ?) "
                   "WHERE id = ? AND status = 'running' AND cancel_requested = 0 AND (?3 = 0 OR attempts = ?3)");
  update.bind(1, progress).bind(2, id).bind(3, attempt).run();
  if (db_.changes() > 0) return true;
  end_if_cancel_requested(id, attempt);
  return false;
}

std::size_t SqliteJobStore::fail_poison(const std::string& where, std::int64_t now, const std::string& cause) {
  if (max_attempts_ <= 0) return 0;
  std::vector<std::pair<std::string, int>> poison;
  {
    Statement query(db_, "SELECT id, attempts FROM jobs WHERE " + where + " AND attempts - spared_attempts >= ?2");
    if (where.find("?1") != std::string::npos) query.bind(1, now);
    query.bind(2, max_attempts_);
    while (query.step()) poison.emplace_back(query.column_text(0), static_cast<int>(query.column_int64(1)));
  }
  for (const auto& [id, attempts] : poison) {
    Statement fail(db_,
                   "UPDATE jobs SET status = 'failed', error = ?, finished_at = ?, lease_expires_ms = NULL "
                   "WHERE id = ? AND status = 'running'");
    fail.bind(1, worker_crashed_problem(attempts, max_attempts_, cause, "").dump())
        .bind(2, utc_now_rfc3339())
        .bind(3, id)
        .run();
  }
  return poison.size();
}

bool SqliteJobStore::finish(const std::string& id, const char* status, const char* column, const std::string& text,
                            int attempt) {
  std::lock_guard lock(mutex_);
  check_identity();
  Transaction transaction(db_);
  const bool done = finish_locked(id, status, column, text, attempt);
  settle_shards();
  transaction.commit();
  flush_log();
  return done;
}

bool SqliteJobStore::finish_locked(const std::string& id, const char* status, const char* column, const std::string& text,
                                   int attempt) {
  // 'status = running' in the WHERE clause is what makes this happen at most once.
  const bool is_result = std::string_view(column) == "result";
  Statement update(db_, std::string("UPDATE jobs SET status = ?1, ") + column +
                            " = ?2, result_checksum = ?6, finished_at = ?3, lease_expires_ms = NULL, "
                            "progress = CASE WHEN ?1 = 'succeeded' THEN 1 ELSE progress END "
                            "WHERE id = ?4 AND status = 'running' AND cancel_requested = 0 "
                            "AND (?5 = 0 OR attempts = ?5)");
  // The text outlives `update`: bound without a copy (a result may be --max-result-mb).
  update.bind(1, status).bind_static(2, text).bind(3, utc_now_rfc3339()).bind(4, id).bind(5, attempt);
  if (is_result) {
    update.bind(6, stored_checksum(text));
  } else {
    update.bind_null(6);
  }
  update.run();
  if (db_.changes() > 0) return true;
  end_if_cancel_requested(id, attempt);  // the work is discarded: the client asked for it to stop
  return false;
}

bool SqliteJobStore::complete(const std::string& id, const nlohmann::json& result, int attempt) {
  return finish(id, "succeeded", "result", result.dump(), attempt);
}

bool SqliteJobStore::fail(const std::string& id, const nlohmann::json& problem, int attempt) {
  return finish(id, "failed", "error", problem.dump(), attempt);
}

bool SqliteJobStore::complete_text(const std::string& id, const std::string& result_json, int attempt) {
  return finish(id, "succeeded", "result", result_json, attempt);
}

bool SqliteJobStore::complete_from(const std::string& id, ResultReader& source, int attempt) {
  // The checksum first (one pass over the spool); then, in the transaction that ends the job,
  // the row gets a zeroblob of the result's size and the bytes are written into it through a
  // blob handle, 256 KiB at a time. SQLite never materializes the zeroblob, and a blob write
  // changes the row's pages in place, so the result is never held whole (an UPDATE of another
  // column afterwards would rebuild the whole record). A crash leaves the job running (and
  // re-run), never half-stored.
  std::string piece(std::size_t{256} << 10, '\0');
  StoredChecksum checksum;
  read_result_pieces(id, source, piece,
                     [&](std::size_t, std::size_t n) { checksum.update(std::string_view(piece.data(), n)); });
  std::lock_guard lock(mutex_);
  check_identity();
  Transaction transaction(db_);
  Statement update(db_,
                   "UPDATE jobs SET status = 'succeeded', result = zeroblob(?1), result_checksum = ?5, "
                   "finished_at = ?2, lease_expires_ms = NULL, progress = 1 "
                   "WHERE id = ?3 AND status = 'running' AND cancel_requested = 0 AND (?4 = 0 OR attempts = ?4)");
  update.bind(1, static_cast<std::int64_t>(source.size()))
      .bind(2, utc_now_rfc3339())
      .bind(3, id)
      .bind(4, attempt)
      .bind(5, checksum.hex())
      .run();
  const bool done = db_.changes() > 0;
  if (done) {
    Statement row(db_, "SELECT seq FROM jobs WHERE id = ?");
    row.bind(1, id);
    if (!row.step()) throw std::runtime_error("job '" + id + "' vanished while its result was written");
    sqlite3_blob* blob = nullptr;
    int rc = sqlite3_blob_open(db_.handle(), "main", "jobs", "result", row.column_int64(0), 1, &blob);
    if (rc != SQLITE_OK) {
      if (blob != nullptr) sqlite3_blob_close(blob);
      db_.throw_error(rc, "open the result for writing");
    }
    try {
      read_result_pieces(id, source, piece, [&](std::size_t offset, std::size_t n) {
        rc = sqlite3_blob_write(blob, piece.data(), static_cast<int>(n), static_cast<int>(offset));
        if (rc != SQLITE_OK) db_.throw_error(rc, "write the result");
      });
    } catch (...) {
      sqlite3_blob_close(blob);
      throw;
    }
    rc = sqlite3_blob_close(blob);
    if (rc != SQLITE_OK) db_.throw_error(rc, "write the result");
  } else {
    end_if_cancel_requested(id, attempt);
  }
  settle_shards();
  transaction.commit();
  flush_log();
  return done;
}

std::optional<JobRecord> SqliteJobStore::cancel(const std::string& id) {
  std::lock_guard lock(mutex_);
  check_identity();
  Transaction transaction(db_);
  Statement queued(db_,
                   "UPDATE jobs SET status = 'cancelled', finished_at = ? "
                   "WHERE id = ? AND status = 'queued'");
  queued.bind(1, utc_now_rfc3339()).bind(2, id).run();
  if (db_.changes() == 0) {
    Statement running(db_,
                      "UPDATE jobs SET cancel_requested = 1 WHERE id = ? AND status = 'running'");
    running.bind(1, id).run();
  }
  settle_shards();
  auto job = load(id, false);
  transaction.commit();
  flush_log();
  return job;
}

bool SqliteJobStore::requeue(const std::string& id, int attempt) {
  std::lock_guard lock(mutex_);
  check_identity();
  Statement update(db_,
                   "UPDATE jobs SET status = 'queued', progress = 0, started_at = NULL, lease_expires_ms = NULL "
                   "WHERE id = ? AND status = 'running' AND cancel_requested = 0 AND (?2 = 0 OR attempts = ?2)");
  update.bind(1, id).bind(2, attempt).run();
  const bool done = db_.changes() > 0;
  if (!done) end_if_cancel_requested(id, attempt);
  flush_log();
  return done;
}

bool SqliteJobStore::requeue_for(const std::string& id, int attempt, const RequeueReason& why) {
  std::lock_guard lock(mutex_);
  check_identity();
  Statement update(db_,
                   "UPDATE jobs SET status = 'queued', progress = 0, started_at = NULL, lease_expires_ms = NULL, "
                   "requeued = ?3, spared_attempts = spared_attempts + ?4 "
                   "WHERE id = ?1 AND status = 'running' AND cancel_requested = 0 AND (?2 = 0 OR attempts = ?2)");
  const nlohmann::json record{{"reason", why.reason}, {"detail", why.detail}, {"attempt", attempt}};
  update.bind(1, id).bind(2, attempt).bind(3, record.dump()).bind(4, why.spare_attempt ? 1 : 0).run();
  const bool done = db_.changes() > 0;
  if (!done) end_if_cancel_requested(id, attempt);
  flush_log();
  return done;
}

std::size_t SqliteJobStore::renew_leases(const std::vector<JobLease>& held) {
  if (held.empty()) return 0;
  std::lock_guard lock(mutex_);
  check_identity();
  Transaction transaction(db_);
  Statement update(db_,
                   "UPDATE jobs SET lease_expires_ms = ? "
                   "WHERE id = ? AND attempts = ? AND status = 'running' AND node = ?");
  const std::int64_t until = now_ms() + lease_.count();
  std::size_t renewed = 0;
  for (const JobLease& lease : held) {
    update.bind(1, until).bind(2, lease.id).bind(3, lease.attempt).bind(4, node_).run();
    renewed += static_cast<std::size_t>(db_.changes());
    update.reset();
  }
  transaction.commit();
  return renewed;
}

std::size_t SqliteJobStore::requeue_expired() {
  // As at open: a cancel requested of a job whose worker is gone ends it; the others queue again
  // and keep their place (seq). Their attempt is counted; the next claim takes a new one.
  std::lock_guard lock(mutex_);
  check_identity();
  Transaction transaction(db_);
  const std::int64_t now = now_ms();
  Statement cancelled(db_,
                      "UPDATE jobs SET status = 'cancelled', finished_at = ?, lease_expires_ms = NULL "
                      "WHERE status = 'running' AND cancel_requested = 1 AND lease_expires_ms < ?");
  cancelled.bind(1, utc_now_rfc3339()).bind(2, now).run();
  fail_poison("status = 'running' AND lease_expires_ms < ?1", now, "the loss of its lease (its worker stopped renewing it)");
  Statement requeue(db_,
                    "UPDATE jobs SET status = 'queued', progress = 0, started_at = NULL, lease_expires_ms = NULL "
                    "WHERE status = 'running' AND lease_expires_ms < ?");
  requeue.bind(1, now).run();
  const auto count = static_cast<std::size_t>(db_.changes());
  settle_shards();
  transaction.commit();
  flush_log();  // with the lease renewals before it: once a heartbeat
  return count;
}

StoreHealth SqliteJobStore::health() const {
  StoreHealth health{"sqlite", false, db_.path(), "", ""};
  try {
    std::lock_guard lock(mutex_);
    Statement query(db_, "SELECT 1");
    health.reachable = query.step();
    try {
      const_cast<SqliteJobStore*>(this)->check_identity();
    } catch (const StoreReplaced& e) {
      health.degraded_reason = "store-replaced";
      health.degraded_detail = e.what();
    }
  } catch (const std::exception& e) {
    health.detail += std::string(": ") + e.what();
  }
  return health;
}

std::unique_ptr<CacheStore> SqliteJobStore::open_cache(std::int64_t limit_bytes) {
  return std::make_unique<SqliteResultCache>(db_.path(), limit_bytes);
}

bool SqliteJobStore::cancel_requested(const std::string& id) const {
  std::lock_guard lock(mutex_);
  Statement query(db_, "SELECT cancel_requested FROM jobs WHERE id = ?");
  query.bind(1, id);
  return query.step() && query.column_int64(0) != 0;
}

std::map<std::pair<std::string, std::string>, std::size_t> SqliteJobStore::count_by_kind_and_status() const {
  std::map<std::pair<std::string, std::string>, std::size_t> counts;
  std::lock_guard lock(mutex_);
  Statement query(db_, "SELECT kind, status, COUNT(*) FROM jobs GROUP BY kind, status");
  while (query.step()) {
    counts[{query.column_text(0), query.column_text(1)}] = static_cast<std::size_t>(query.column_int64(2));
  }
  return counts;
}

SqliteResultReader::SqliteResultReader(const std::string& database_path, std::int64_t rowid)
    : db_(database_path) {
  const int rc = sqlite3_blob_open(db_.handle(), "main", "jobs", "result", rowid, 0, &blob_);
  if (rc != SQLITE_OK) db_.throw_error(rc, "open the stored result for reading");
  size_ = static_cast<std::size_t>(sqlite3_blob_bytes(blob_));
}

SqliteResultReader::~SqliteResultReader() {
  if (blob_ != nullptr) sqlite3_blob_close(blob_);
}

bool SqliteResultReader::read(std::size_t offset, char* out, std::size_t n) {
  if (offset > size_ || n > size_ - offset) return false;
  return sqlite3_blob_read(blob_, out, static_cast<int>(n), static_cast<int>(offset)) == SQLITE_OK;
}

std::optional<std::size_t> SqliteJobStore::result_size(const std::string& id) const {
  // The size from a blob handle, which reads no content: length(CAST(result AS BLOB)) loads the
  // whole result into memory (--max-result-mb) to measure it.
  std::lock_guard lock(mutex_);
  Statement query(db_, "SELECT seq FROM jobs WHERE id = ? AND result IS NOT NULL");
  query.bind(1, id);
  if (!query.step()) return std::nullopt;
  sqlite3_blob* blob = nullptr;
  const int rc = sqlite3_blob_open(db_.handle(), "main", "jobs", "result", query.column_int64(0), 0, &blob);
  if (rc != SQLITE_OK) {
    if (blob != nullptr) sqlite3_blob_close(blob);
    db_.throw_error(rc, "open the stored result to measure it");
  }
  const auto bytes = static_cast<std::size_t>(sqlite3_blob_bytes(blob));
  sqlite3_blob_close(blob);
  return bytes;
}

std::unique_ptr<ResultReader> SqliteJobStore::open_result(const std::string& id) const {
  std::int64_t rowid = 0;
  std::optional<std::string> checksum;
  {
    std::lock_guard lock(mutex_);
    Statement query(db_, "SELECT seq, result_checksum FROM jobs WHERE id = ? AND result IS NOT NULL");
    query.bind(1, id);
    if (!query.step()) return nullptr;
    rowid = query.column_int64(0);
    if (!query.is_null(1)) checksum = query.column_text(1);
  }
  auto reader = std::make_unique<SqliteResultReader>(db_.path(), rowid);
  if (checksum) verify_result_reader(id, *reader, *checksum);
  return reader;
}

std::size_t SqliteJobStore::queue_depth() const {
  std::lock_guard lock(mutex_);
  Statement query(db_, "SELECT COUNT(*) FROM jobs WHERE status = 'queued'");
  query.step();
  return static_cast<std::size_t>(query.column_int64(0));
}

std::map<std::string, std::size_t> SqliteJobStore::count_by_status() const {
  std::map<std::string, std::size_t> counts;
  for (const std::string& status : job_statuses()) counts[status] = 0;
  std::lock_guard lock(mutex_);
  Statement query(db_, "SELECT status, COUNT(*) FROM jobs GROUP BY status");
  while (query.step()) {
    counts[query.column_text(0)] = static_cast<std::size_t>(query.column_int64(1));
  }
  return counts;
}

int SqliteJobStore::schema_version() const {
  std::lock_guard lock(mutex_);
  Statement query(db_, "SELECT COALESCE(MAX(version), 0) FROM schema_version");
  query.step();
  return static_cast<int>(query.column_int64(0));
}

std::string SqliteJobStore::journal_mode() const {
  std::lock_guard lock(mutex_);
  return db_.query_text("PRAGMA journal_mode");
}

std::string SqliteJobStore::integrity_check() const {
  std::lock_guard lock(mutex_);
  return db_.integrity_check();
}

}  // namespace aeroresp::server
