#include "server/store/postgresql/pg_job_store.hpp"
#include "server/worker/worker_problems.hpp"

#include <libpq-fe.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <random>
#include <stdexcept>

#include "server/store/postgresql/pg_result_cache.hpp"
#include "server/store/stored_checksum.hpp"

namespace aeroresp::server {
namespace {

// Schema migrations, in order: entry i takes the database from version i to i + 1. Append new
// ones; never edit a released one. They mirror the SQLite file's (server/store/sqlite/sqlite_job_store.cpp),
// version for version, with PostgreSQL's types: results are bytea stored uncompressed out of line (STORAGE EXTERNAL)
// so a streamed read of a slice fetches only that slice.
constexpr std::array<const char*, 6> kPgMigrations = {
    // v1. The jobs table. The queue index is partial and matches claim_next's ORDER BY, so a
    // claim is an index seek whatever the history.
    R"sql(
CREATE TABLE jobs (
  seq              BIGINT GENERATED ALWAYS AS IDENTITY PRIMARY KEY,
  id               TEXT    NOT NULL UNIQUE,
  kind             TEXT    NOT NULL,
  status           TEXT    NOT NULL
                   CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
  progress         DOUBLE PRECISION NOT NULL DEFAULT 0 CHECK (progress >= 0 AND progress <= 1),
  priority         INTEGER NOT NULL DEFAULT 0,
  submitted_at     TEXT    NOT NULL,
  started_at       TEXT,
  finished_at      TEXT,
  request          TEXT    NOT NULL,
  result           BYTEA,
  error            TEXT,
  idempotency_key  TEXT,
  attempts         INTEGER NOT NULL DEFAULT 0,
  cancel_requested BOOLEAN NOT NULL DEFAULT false
);
ALTER TABLE jobs ALTER COLUMN result SET STORAGE EXTERNAL;
CREATE INDEX jobs_queue ON jobs (priority DESC, seq) WHERE status = 'queued';
CREATE INDEX jobs_status_kind ON jobs (status, kind);
CREATE UNIQUE INDEX jobs_idempotency_key ON jobs (idempotency_key) WHERE idempotency_key IS NOT NULL;
)sql",
    // v2. The impulse-response / growth-function cache shared by every node (server/
    // pg_result_cache.*); last_used (ms since the epoch) orders the least-recently-used eviction.
    R"sql(
CREATE TABLE cache_entries (
  key        TEXT   PRIMARY KEY,
  kind       TEXT   NOT NULL,
  material   TEXT   NOT NULL,
  bytes      BYTEA  NOT NULL,
  size       BIGINT NOT NULL,
  created_at TEXT   NOT NULL,
  last_used  BIGINT NOT NULL,
  hits       BIGINT NOT NULL DEFAULT 0
);
CREATE INDEX cache_entries_lru ON cache_entries (last_used);
)sql",
    // v3. Claims record the node and a lease expiry on the database's clock; attempts is the
    // fencing token of the claim's writes.
    R"sql(
ALTER TABLE jobs ADD COLUMN node TEXT;
ALTER TABLE jobs ADD COLUMN lease_expires_at TIMESTAMPTZ;
CREATE INDEX jobs_leases ON jobs (lease_expires_at) WHERE status = 'running';
)sql",
    // v4. Shards, as the SQLite store's v4.
    R"sql(
ALTER TABLE jobs ADD COLUMN parent TEXT;
ALTER TABLE jobs ADD COLUMN shard INTEGER;
ALTER TABLE jobs ADD COLUMN shards_total INTEGER NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN shards_pending INTEGER NOT NULL DEFAULT 0;
CREATE INDEX jobs_parent ON jobs (parent, shard) WHERE parent IS NOT NULL;
CREATE INDEX jobs_sharded ON jobs (status) WHERE shards_total > 0;
)sql",
    // v5. Checksums of stored bytes, why a job last went back to the queue, spared attempts: as
    // the SQLite store's v5.
    R"sql(
ALTER TABLE jobs ADD COLUMN result_checksum TEXT;
ALTER TABLE jobs ADD COLUMN requeued TEXT;
ALTER TABLE jobs ADD COLUMN spared_attempts INTEGER NOT NULL DEFAULT 0;
ALTER TABLE cache_entries ADD COLUMN checksum TEXT;
)sql",
    // v6. The SQLite store rebuilds its jobs table with result as the last column (its piecewise
    // blob writes need that); PostgreSQL keeps a bytea out of line whatever its position, so
    // here the version only keeps the two in step.
    R"sql(
SELECT 1;
)sql",
};

// An arbitrary constant: the advisory lock that serializes migrations of nodes starting at once.
constexpr const char* kMigrationLock = "7262551017";

constexpr const char* kPgColumns =
    "id, kind, status, progress, submitted_at, started_at, finished_at, priority, request, "
    "idempotency_key, attempts, cancel_requested, error, node, parent, shard, shards_total, shards_pending, "
    "requeued, spared_attempts";

// A parent's view of its shards (JobRecord::shards_started_at, shards_progress), after the result.
constexpr const char* kPgShardViewColumns =
    ", CASE WHEN shards_total > 0 THEN (SELECT MIN(s.started_at) FROM jobs AS s WHERE s.parent = jobs.id) END"
    ", CASE WHEN shards_total > 0 THEN (SELECT SUM(CASE WHEN s.status = 'succeeded' THEN 1.0 ELSE s.progress END) "
    "                                   FROM jobs AS s WHERE s.parent = jobs.id) END";

// A parent whose shards have started shows running (JobRecord::shown_status), as a condition.
constexpr const char* kPgParentStartedSql =
    "(shards_total > 0 AND EXISTS (SELECT 1 FROM jobs AS s WHERE s.parent = jobs.id AND s.started_at IS NOT NULL))";

// Every read of pg_select_sql carries the shard view; read it with read_pg_record(..., true).
std::string pg_select_sql(bool with_result, const std::string& rest) {
  return std::string("SELECT ") + kPgColumns + (with_result ? ", convert_from(result, 'UTF8')" : ", NULL") +
         kPgShardViewColumns + " FROM jobs " + rest;
}

JobRecord read_pg_record(const PgResult& rows, int r, bool shard_view = false) {
  JobRecord job;
  job.id = rows.text(r, 0);
  job.kind = rows.text(r, 1);
  job.status = rows.text(r, 2);
  job.progress = rows.number(r, 3);
  job.submitted_at = rows.text(r, 4);
  job.started_at = rows.text(r, 5);
  job.finished_at = rows.text(r, 6);
  job.priority = static_cast<int>(rows.int64(r, 7));
  job.request = nlohmann::json::parse(rows.text(r, 8));
  if (!rows.is_null(r, 9)) job.idempotency_key = rows.text(r, 9);
  job.attempts = static_cast<int>(rows.int64(r, 10));
  job.cancel_requested = rows.boolean(r, 11);
  if (!rows.is_null(r, 12)) job.error = nlohmann::json::parse(rows.text(r, 12));
  job.node = rows.text(r, 13);
  job.parent = rows.text(r, 14);
  job.shard = rows.is_null(r, 15) ? -1 : static_cast<int>(rows.int64(r, 15));
  job.shards_total = static_cast<int>(rows.int64(r, 16));
  job.shards_done = job.shards_total - static_cast<int>(rows.int64(r, 17));
  if (!rows.is_null(r, 18)) job.requeued = nlohmann::json::parse(rows.text(r, 18));
  job.spared_attempts = static_cast<int>(rows.int64(r, 19));
  if (!rows.is_null(r, 20)) job.result = nlohmann::json::parse(rows.text(r, 20));
  if (shard_view) {
    if (!rows.is_null(r, 21)) job.shards_started_at = rows.text(r, 21);
    if (!rows.is_null(r, 22)) job.shards_progress = rows.number(r, 22);
  }
  return job;
}

std::string new_id() { return random_job_id(); }

std::string lease_seconds(std::chrono::milliseconds lease) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", static_cast<double>(lease.count()) / 1000.0);
  return text;
}

// A transaction on one pooled connection; rolled back unless committed.
class PgTransaction {
 public:
  explicit PgTransaction(PgConnection& connection) : connection_(connection) { connection_.exec("BEGIN"); }
  ~PgTransaction() {
    if (!done_ && connection_.ok()) {
      try {
        connection_.exec("ROLLBACK");
      } catch (...) {
      }
    }
  }
  PgTransaction(const PgTransaction&) = delete;
  PgTransaction& operator=(const PgTransaction&) = delete;
  void commit() {
    connection_.exec("COMMIT");
    done_ = true;
  }

 private:
  PgConnection& connection_;
  bool done_ = false;
};

// Reads a stored result in slices: substring() of an uncompressed out-of-line bytea fetches
// only the TOAST chunks of the slice.
class PgResultReader final : public ResultReader {
 public:
  PgResultReader(PgPool& pool, std::string id, std::size_t size) : pool_(pool), id_(std::move(id)), size_(size) {}
  std::size_t size() const noexcept override { return size_; }
  bool read(std::size_t offset, char* out, std::size_t n) override {
    if (offset > size_ || n > size_ - offset) return false;
    try {
      const PgResult rows = pool_.exec("SELECT substring(result FROM $2::integer FOR $3::integer) FROM jobs WHERE id = $1",
                                       {id_, static_cast<std::int64_t>(offset + 1), static_cast<std::int64_t>(n)},
                                       /*binary_result=*/true);
      if (rows.rows() != 1) return false;
      const std::string bytes = rows.text(0, 0);
      if (bytes.size() != n) return false;
      std::copy(bytes.begin(), bytes.end(), out);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  }

 private:
  PgPool& pool_;
  std::string id_;
  std::size_t size_;
};

}  // namespace

PgJobStore::PgJobStore(const std::string& url, const StoreOptions& options)
    : location_(describe_conninfo(url)),
      node_(options.node.empty() ? default_node_name() : options.node),
      lease_(options.lease),
      pool_(url, options.connections),
      max_attempts_(options.max_attempts) {
  // Deployments (and tests) in separate schemas of one database hear only their own changes.
  channel_ = "aeroresp_" + pool_.exec("SELECT current_schema()").text(0, 0);
  migrate();
  listener_connection_ = open_listener();
  requeued_at_open_ = recover_interrupted();
  wake_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (wake_fd_ < 0) throw std::runtime_error("eventfd failed for the PostgreSQL listener");
  listening_ = true;
  listener_ = std::thread([this] { listen_loop(); });
}

PgJobStore::~PgJobStore() {
  stopping_ = true;
  if (wake_fd_ >= 0) {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
  }
  if (listener_.joinable()) listener_.join();
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

void PgJobStore::migrate() {
  PgPool::Handle connection = pool_.acquire();
  PgTransaction transaction(*connection);
  connection->exec(std::string("SELECT pg_advisory_xact_lock(") + kMigrationLock + ")");
  connection->exec("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)");
  const auto version =
      static_cast<std::size_t>(connection->exec("SELECT COALESCE(MAX(version), 0) FROM schema_version").int64(0, 0));
  if (version > kPgMigrations.size()) {
    throw std::runtime_error("database " + location_ + " has schema version " + std::to_string(version) +
                             ", newer than this build's " + std::to_string(kPgMigrations.size()));
  }
  for (std::size_t v = version; v < kPgMigrations.size(); ++v) {
    connection->exec_script(kPgMigrations[v]);
    connection->exec("INSERT INTO schema_version (version) VALUES ($1::int)", {static_cast<std::int64_t>(v + 1)});
  }
  transaction.commit();
}

std::unique_ptr<PgConnection> PgJobStore::open_listener() {
  auto connection = std::make_unique<PgConnection>(pool_.conninfo());
  const PgResult locked = connection->exec(
      "SELECT pg_try_advisory_lock(hashtext('aeroresp-node'), hashtext(current_schema() || ':' || $1))", {node_});
  if (!locked.boolean(0, 0)) {
    throw std::runtime_error("node '" + node_ + "' is already running against " + location_ +
                             "; give every server its own --node name");
  }
  connection->exec("LISTEN \"" + channel_ + "\"");
  return connection;
}

std::size_t PgJobStore::recover_interrupted() {
  // This node's lock is held, so no other process of the same name is alive: its running jobs
  // were cut off by a crash and go back to the queue at once (others wait for their lease).
  pool_.exec("UPDATE jobs SET status = 'cancelled', finished_at = $2, lease_expires_at = NULL "
             "WHERE status = 'running' AND node = $1 AND cancel_requested",
             {node_, utc_now_rfc3339()});
  failed_at_open_ = fail_poison("status = 'running' AND node = $1", {node_}, "the end of the server process while it ran");
  const PgResult requeued = pool_.exec(
      "UPDATE jobs SET status = 'queued', progress = 0, started_at = NULL, lease_expires_at = NULL "
      "WHERE status = 'running' AND node = $1",
      {node_});
  const auto count = static_cast<std::size_t>(requeued.affected());
  settle_shards();
  if (count > 0) notify("q");
  return count;
}

std::size_t PgJobStore::fail_poison(const std::string& where, const std::vector<PgParam>& params,
                                    const std::string& cause) {
  if (max_attempts_ <= 0) return 0;
  std::vector<PgParam> select_params = params;
  select_params.emplace_back(max_attempts_);
  const PgResult poison = pool_.exec("SELECT id, attempts FROM jobs WHERE " + where + " AND attempts - spared_attempts >= $" +
                                         std::to_string(select_params.size()) + "::int",
                                     select_params);
  std::size_t failed = 0;
  for (int r = 0; r < poison.rows(); ++r) {
    const std::string id = poison.text(r, 0);
    const int attempts = static_cast<int>(poison.int64(r, 1));
    // The attempt in the WHERE clause: a node that claimed it again meanwhile keeps it.
    const PgResult rows = pool_.exec(
        "WITH u AS (UPDATE jobs SET status = 'failed', error = $1, finished_at = $2, lease_expires_at = NULL "
        "WHERE id = $3 AND status = 'running' AND attempts = $4::int RETURNING id) "
        "SELECT pg_notify($5, 'e:' || id) FROM u",
        {worker_crashed_problem(attempts, max_attempts_, cause, "").dump(), utc_now_rfc3339(), id, attempts, channel_});
    failed += static_cast<std::size_t>(rows.rows());
  }
  return failed;
}

void PgJobStore::notify(const std::string& payload) {
  pool_.exec("SELECT pg_notify($1, $2)", {channel_, payload});
}

std::optional<JobRecord> PgJobStore::load(const std::string& id, bool with_result) const {
  const PgResult rows = pool_.exec(pg_select_sql(with_result, "WHERE id = $1"), {id});
  if (rows.rows() == 0) return std::nullopt;
  return read_pg_record(rows, 0, true);
}

JobStore::SubmitOutcome PgJobStore::submit(const std::string& kind, const nlohmann::json& request, int priority,
                                           std::optional<std::string> idempotency_key,
                                           std::optional<std::size_t> max_queued) {
  const std::string canonical = request.dump();
  SubmitOutcome outcome;
  if (max_queued) {
    const PgResult queued = pool_.exec("SELECT COUNT(*) FROM jobs WHERE status = 'queued'", {});
    if (queued.rows() == 1 && static_cast<std::size_t>(queued.int64(0, 0)) >= *max_queued) {
      // A replay of an accepted key still gets its job.
      if (idempotency_key) {
        const PgResult existing = pool_.exec(pg_select_sql(false, "WHERE idempotency_key = $1"), {idempotency_key});
        if (existing.rows() == 1) {
          outcome.job = read_pg_record(existing, 0, true);
          outcome.conflict = outcome.job.kind != kind || existing.text(0, 8) != canonical;
          return outcome;
        }
      }
      outcome.queue_full = true;
      return outcome;
    }
  }
  // One statement: the insert (or the key's earlier job, whose unique index makes concurrent
  // submits of one key wait for each other) and the wake-up of every node's idle workers, sent
  // when it commits.
  const PgResult inserted = pool_.exec(
      std::string("WITH ins AS (INSERT INTO jobs (id, kind, status, priority, submitted_at, request, idempotency_key) "
                  "VALUES ($1, $2, 'queued', $3::int, $4, $5, $6) "
                  "ON CONFLICT (idempotency_key) WHERE idempotency_key IS NOT NULL DO NOTHING RETURNING ") +
          kPgColumns + ", NULL::text AS result) SELECT ins.*, pg_notify($7, 'q') FROM ins",
      {new_id(), kind, priority, utc_now_rfc3339(), canonical, idempotency_key, channel_});
  if (inserted.rows() == 1) {
    outcome.job = read_pg_record(inserted, 0);
    outcome.created = true;
    return outcome;
  }
  const PgResult existing = pool_.exec(pg_select_sql(false, "WHERE idempotency_key = $1"), {idempotency_key});
  if (existing.rows() == 0) {
    throw std::runtime_error("job with Idempotency-Key '" + idempotency_key.value_or("") + "' vanished");
  }
  outcome.job = read_pg_record(existing, 0, true);
  outcome.conflict = outcome.job.kind != kind || existing.text(0, 8) != canonical;
  return outcome;
}

JobStore::SubmitOutcome PgJobStore::submit_sharded(const std::string& kind, const nlohmann::json& request,
                                                   const std::vector<nlohmann::json>& shards, int priority,
                                                   std::optional<std::string> idempotency_key,
                                                   std::optional<std::size_t> max_queued) {
  const std::string canonical = request.dump();
  SubmitOutcome outcome;
  PgPool::Handle connection = pool_.acquire();
  PgTransaction transaction(*connection);
  if (idempotency_key) {
    // Concurrent submits of one key: the second waits on this lock, then finds the first's job.
    connection->exec("SELECT pg_advisory_xact_lock(hashtext('aeroresp-key'), hashtext($1))", {idempotency_key});
    const PgResult existing = connection->exec(pg_select_sql(false, "WHERE idempotency_key = $1"), {idempotency_key});
    if (existing.rows() == 1) {
      outcome.job = read_pg_record(existing, 0, true);
      outcome.conflict = outcome.job.kind != kind || existing.text(0, 8) != canonical;
      return outcome;
    }
  }
  if (max_queued) {
    const PgResult queued = connection->exec("SELECT COUNT(*) FROM jobs WHERE status = 'queued'", {});
    if (queued.rows() == 1 && static_cast<std::size_t>(queued.int64(0, 0)) + shards.size() >= *max_queued) {
      outcome.queue_full = true;
      return outcome;
    }
  }
  const std::string id = new_id(), now = utc_now_rfc3339();
  const auto count = static_cast<std::int64_t>(shards.size());
  connection->exec("INSERT INTO jobs (id, kind, status, priority, submitted_at, request, idempotency_key, shards_total, "
                   "shards_pending) VALUES ($1, $2, 'queued', $3::int, $4, $5, $6, $7::int, $7::int)",
                   {id, kind, priority, now, canonical, idempotency_key, count});
  for (std::int64_t i = 0; i < count; ++i) {
    connection->exec("INSERT INTO jobs (id, kind, status, priority, submitted_at, request, parent, shard) "
                     "VALUES ($1, $2, 'queued', $3::int, $4, $5, $6, $7::int)",
                     {new_id(), kind, priority, now, shards[static_cast<std::size_t>(i)].dump(), id, i});
  }
  connection->exec("SELECT pg_notify($1, 'q')", {channel_});
  const PgResult inserted = connection->exec(pg_select_sql(false, "WHERE id = $1"), {id});
  transaction.commit();
  outcome.job = read_pg_record(inserted, 0, true);
  outcome.created = true;
  return outcome;
}

std::vector<std::string> PgJobStore::shard_results(const std::string& parent_id) const {
  const PgResult rows = pool_.exec("SELECT status, result, result_checksum, id FROM jobs WHERE parent = $1 ORDER BY shard",
                                   {parent_id}, /*binary_result=*/true);
  std::vector<std::string> results;
  for (int r = 0; r < rows.rows(); ++r) {
    if (rows.text(r, 0) != "succeeded" || rows.is_null(r, 1)) return {};
    results.push_back(rows.text(r, 1));
    if (!rows.is_null(r, 2)) verify_stored_result(rows.text(r, 3), results.back(), rows.text(r, 2));
  }
  return results;
}

void PgJobStore::settle_shards() {
  // One settle at a time across the nodes (an advisory lock taken before the statements' own
  // snapshots), so the last shard's settle sees every shard that finished before it.
  PgPool::Handle connection = pool_.acquire();
  PgTransaction transaction(*connection);
  connection->exec("SELECT pg_advisory_xact_lock(hashtext('aeroresp-shards'))");
  const std::string now = utc_now_rfc3339();
  connection->exec(
      "WITH u AS (UPDATE jobs SET shards_pending = (SELECT COUNT(*) FROM jobs AS s "
      "                                            WHERE s.parent = jobs.id AND s.status <> 'succeeded') "
      "  WHERE shards_total > 0 AND status = 'queued' RETURNING shards_pending) "
      "SELECT pg_notify($1, 'q') FROM u WHERE shards_pending = 0 LIMIT 1",
      {channel_});
  connection->exec(
      "WITH u AS (UPDATE jobs SET status = 'failed', finished_at = $1, lease_expires_at = NULL, "
      "  error = COALESCE((SELECT s.error FROM jobs AS s WHERE s.parent = jobs.id AND s.status = 'failed' "
      "                    ORDER BY s.shard LIMIT 1), $2) "
      "  WHERE shards_total > 0 AND status IN ('queued', 'running') AND EXISTS "
      "    (SELECT 1 FROM jobs AS s WHERE s.parent = jobs.id AND s.status IN ('failed', 'cancelled')) RETURNING id) "
      "SELECT pg_notify($3, 'e:' || id) FROM u",
      {now, shard_cancelled_problem().dump(), channel_});
  connection->exec(
      "WITH u AS (UPDATE jobs SET status = 'cancelled', finished_at = $1 WHERE status = 'queued' AND parent IN "
      "  (SELECT id FROM jobs WHERE shards_total > 0 AND status IN ('failed', 'cancelled')) RETURNING id) "
      "SELECT pg_notify($2, 'e:' || id) FROM u",
      {now, channel_});
  connection->exec(
      "WITH u AS (UPDATE jobs SET cancel_requested = true WHERE status = 'running' AND NOT cancel_requested AND "
      "  parent IN (SELECT id FROM jobs WHERE shards_total > 0 AND status IN ('failed', 'cancelled')) RETURNING id) "
      "SELECT pg_notify($1, 'k:' || id) FROM u",
      {channel_});
  transaction.commit();
}

std::optional<JobRecord> PgJobStore::get(const std::string& id, bool with_result) const {
  return load(id, with_result);
}

std::optional<std::string> PgJobStore::result_text(const std::string& id) const {
  const PgResult rows = pool_.exec("SELECT result, result_checksum FROM jobs WHERE id = $1 AND result IS NOT NULL", {id},
                                   /*binary_result=*/true);
  if (rows.rows() == 0) return std::nullopt;
  std::string text = rows.text(0, 0);
  if (!rows.is_null(0, 1)) verify_stored_result(id, text, rows.text(0, 1));
  return text;
}

std::optional<std::size_t> PgJobStore::result_size(const std::string& id) const {
  const PgResult rows = pool_.exec("SELECT octet_length(result) FROM jobs WHERE id = $1 AND result IS NOT NULL", {id});
  if (rows.rows() == 0) return std::nullopt;
  return static_cast<std::size_t>(rows.int64(0, 0));
}

std::unique_ptr<ResultReader> PgJobStore::open_result(const std::string& id) const {
  const PgResult rows =
      pool_.exec("SELECT octet_length(result), result_checksum FROM jobs WHERE id = $1 AND result IS NOT NULL", {id});
  if (rows.rows() == 0) return nullptr;
  auto reader = std::make_unique<PgResultReader>(pool_, id, static_cast<std::size_t>(rows.int64(0, 0)));
  if (!rows.is_null(0, 1)) verify_result_reader(id, *reader, rows.text(0, 1));
  return reader;
}

std::vector<JobRecord> PgJobStore::list(std::optional<std::string> status, std::optional<std::string> kind,
                                        int limit, std::optional<std::string> parent,
                                        std::optional<std::string> before) const {
  check_list_arguments(limit, status);
  // The shown status: a parent whose shards have started is running, not queued.
  std::string status_sql = "($1::text IS NULL OR status = $1)";
  if (status == "running") {
    status_sql = std::string("($1::text = 'running' AND (status = 'running' OR (status = 'queued' AND ") +
                 kPgParentStartedSql + ")))";
  }
  if (status == "queued") {
    status_sql = std::string("($1::text = 'queued' AND status = 'queued' AND NOT ") + kPgParentStartedSql + ")";
  }
  const PgResult rows = pool_.exec(
      pg_select_sql(false, "WHERE " + status_sql + " AND ($2::text IS NULL OR kind = $2) "
                           "AND (CASE WHEN $4::text IS NULL THEN parent IS NULL ELSE parent = $4 END) "
                           "AND ($5::text IS NULL OR seq < (SELECT b.seq FROM jobs AS b WHERE b.id = $5)) "
                           "ORDER BY seq DESC LIMIT $3::int"),
      {status, kind, limit, parent, before});
  std::vector<JobRecord> jobs;
  jobs.reserve(static_cast<std::size_t>(rows.rows()));
  for (int r = 0; r < rows.rows(); ++r) jobs.push_back(read_pg_record(rows, r, true));
  return jobs;
}

std::optional<JobRecord> PgJobStore::claim_next() {
  // SKIP LOCKED: a claimer on another node holding the head row's lock makes this one take the
  // next row instead of waiting for it.
  const PgResult rows = pool_.exec(
      std::string("UPDATE jobs SET status = 'running', started_at = $1, attempts = attempts + 1, node = $2, "
                  "progress = 0, lease_expires_at = clock_timestamp() + make_interval(secs => $3::double precision) "
                  "WHERE status = 'queued' AND shards_pending = 0 AND seq = (SELECT seq FROM jobs "
                  "WHERE status = 'queued' AND shards_pending = 0 "
                  "ORDER BY priority DESC, seq LIMIT 1 FOR UPDATE SKIP LOCKED) RETURNING ") +
          kPgColumns + ", NULL::text",
      {utc_now_rfc3339(), node_, lease_seconds(lease_)});
  if (rows.rows() == 0) return std::nullopt;
  JobRecord job = read_pg_record(rows, 0);
  std::lock_guard lock(cancel_mutex_);
  cancel_seen_[job.id] = {std::chrono::steady_clock::now(), job.cancel_requested};
  return job;
}

bool PgJobStore::end_if_cancel_requested(const std::string& id, int attempt) {
  const PgResult rows = pool_.exec(
      "WITH u AS (UPDATE jobs SET status = 'cancelled', finished_at = $2, lease_expires_at = NULL "
      "WHERE id = $1 AND status = 'running' AND cancel_requested AND ($3::int = 0 OR attempts = $3::int) RETURNING id) "
      "SELECT pg_notify($4, 'e:' || id) FROM u",
      {id, utc_now_rfc3339(), attempt, channel_});
  {
    std::lock_guard lock(cancel_mutex_);
    cancel_seen_.erase(id);
  }
  return rows.rows() > 0;
}

bool PgJobStore::set_progress(const std::string& id, double progress, int attempt) {
  if (std::isnan(progress)) throw std::invalid_argument("progress is NaN");
  progress = std::clamp(progress, 0.0, 1.0);
  const PgResult rows = pool_.exec(
      "WITH u AS (UPDATE jobs SET progress = GREATEST(progress, $2::double precision) "
      "WHERE id = $1 AND status = 'running' AND NOT cancel_requested AND ($3::int = 0 OR attempts = $3::int) "
      "RETURNING id) SELECT pg_notify($4, 'c:' || id) FROM u",
      {id, progress, attempt, channel_});
  if (rows.rows() > 0) return true;
  end_if_cancel_requested(id, attempt);
  return false;
}

bool PgJobStore::finish(const std::string& id, const char* status, const char* column, const std::string& text,
                        int attempt) {
  const bool is_result = std::string(column) == "result";
  // 'status = running' and the attempt in the WHERE clause are what make this happen at most
  // once, and only for the attempt that holds the job.
  const PgResult rows = pool_.exec(
      std::string("WITH u AS (UPDATE jobs SET status = $1, ") + column + (is_result ? " = $2::bytea" : " = $2") +
          ", result_checksum = $7, finished_at = $3, lease_expires_at = NULL, "
          "progress = CASE WHEN $1 = 'succeeded' THEN 1 ELSE progress END "
          "WHERE id = $4 AND status = 'running' AND NOT cancel_requested AND ($5::int = 0 OR attempts = $5::int) "
          "RETURNING id, (parent IS NOT NULL OR shards_total > 0) AS sharded) "
          "SELECT pg_notify($6, 'e:' || id), sharded FROM u",
      {std::string(status), is_result ? PgParam::borrowed_bytes(text) : PgParam(text), utc_now_rfc3339(), id, attempt,
       channel_, is_result ? PgParam(stored_checksum(text)) : PgParam()});
  if (rows.rows() > 0) {
    {
      std::lock_guard lock(cancel_mutex_);
      cancel_seen_.erase(id);
    }
    if (rows.boolean(0, 1)) settle_shards();
    return true;
  }
  if (end_if_cancel_requested(id, attempt)) settle_shards();  // the work is discarded: the client asked for it to stop
  return false;
}

bool PgJobStore::complete(const std::string& id, const nlohmann::json& result, int attempt) {
  return finish(id, "succeeded", "result", result.dump(), attempt);
}

bool PgJobStore::complete_text(const std::string& id, const std::string& result_json, int attempt) {
  // The worker's text as it came (its checksum and finiteness were checked there): parsing it
  // into a DOM to dump it again would hold several times the result in this process.
  return finish(id, "succeeded", "result", result_json, attempt);
}

namespace {

// Big-endian bytes of a COPY binary field.
template <typename T>
std::string copy_binary_int(T value) {
  std::string out(sizeof value, '\0');
  for (std::size_t k = 0; k < sizeof value; ++k) {
    out[sizeof value - 1 - k] = static_cast<char>(static_cast<std::uint64_t>(value) >> (8 * k) & 0xff);
  }
  return out;
}

}  // namespace

bool PgJobStore::complete_from(const std::string& id, ResultReader& source, int attempt) {
  // libpq sends a parameter in one message, so a bound result is held whole here (and once
  // more in the message). Instead the bytes go in 256 KiB pieces through COPY … FROM STDIN
  // (binary) into a temporary table of the session, and the UPDATE that ends the job takes them
  // from there, in one transaction: the exactly-once and fencing conditions are finish()'s, and
  // a crash before the commit leaves the job running, nothing stored. The temporary table is
  // the session's own (no migration) and empties at every commit.
  if (source.size() > static_cast<std::size_t>(INT32_MAX)) {
    throw std::runtime_error("the result of job '" + id + "' is larger than a COPY field");
  }
  std::string piece(std::size_t{256} << 10, '\0');
  StoredChecksum checksum;
  read_result_pieces(id, source, piece,
                     [&](std::size_t, std::size_t n) { checksum.update(std::string_view(piece.data(), n)); });
  bool done = false, sharded = false;
  {
    PgPool::Handle connection = pool_.acquire();
    PgTransaction transaction(*connection);
    connection->exec("CREATE TEMP TABLE IF NOT EXISTS aeroresp_result_upload (bytes bytea) ON COMMIT DELETE ROWS");
    connection->exec("ALTER TABLE aeroresp_result_upload ALTER COLUMN bytes SET STORAGE EXTERNAL");
    connection->copy_in("COPY aeroresp_result_upload (bytes) FROM STDIN (FORMAT binary)",
                        [&](const PgConnection::CopySend& send) {
                          static constexpr char kSignature[] = "PGCOPY\n\377\r\n";  // and its NUL
                          send(std::string_view(kSignature, sizeof kSignature));
                          send(copy_binary_int<std::int32_t>(0) + copy_binary_int<std::int32_t>(0));  // flags, extension
                          send(copy_binary_int<std::int16_t>(1) +
                               copy_binary_int<std::int32_t>(static_cast<std::int32_t>(source.size())));
                          read_result_pieces(id, source, piece, [&](std::size_t, std::size_t n) {
                            send(std::string_view(piece.data(), n));
                          });
                          send(copy_binary_int<std::int16_t>(-1));
                        });
    const PgResult rows = connection->exec(
        "WITH u AS (UPDATE jobs SET status = 'succeeded', result = (SELECT bytes FROM aeroresp_result_upload), "
        "result_checksum = $1, finished_at = $2, lease_expires_at = NULL, progress = 1 "
        "WHERE id = $3 AND status = 'running' AND NOT cancel_requested AND ($4::int = 0 OR attempts = $4::int) "
        "RETURNING id, (parent IS NOT NULL OR shards_total > 0) AS sharded) "
        "SELECT pg_notify($5, 'e:' || id), sharded FROM u",
        {checksum.hex(), utc_now_rfc3339(), id, attempt, channel_});
    transaction.commit();
    done = rows.rows() > 0;
    sharded = done && rows.boolean(0, 1);
  }
  if (done) {
    {
      std::lock_guard lock(cancel_mutex_);
      cancel_seen_.erase(id);
    }
    if (sharded) settle_shards();
    return true;
  }
  if (end_if_cancel_requested(id, attempt)) settle_shards();  // the work is discarded: the client asked for it to stop
  return false;
}

bool PgJobStore::fail(const std::string& id, const nlohmann::json& problem, int attempt) {
  return finish(id, "failed", "error", problem.dump(), attempt);
}

std::optional<JobRecord> PgJobStore::cancel(const std::string& id) {
  // One statement: a job is queued or running in its snapshot, never both.
  pool_.exec(
      "WITH q AS (UPDATE jobs SET status = 'cancelled', finished_at = $2 WHERE id = $1 AND status = 'queued' RETURNING id), "
      "r AS (UPDATE jobs SET cancel_requested = true WHERE id = $1 AND status = 'running' RETURNING id) "
      "SELECT pg_notify($3, 'e:' || id) FROM q UNION ALL SELECT pg_notify($3, 'k:' || id) FROM r",
      {id, utc_now_rfc3339(), channel_});
  std::optional<JobRecord> job = load(id, false);
  if (job && (job->shards_total > 0 || !job->parent.empty())) {
    settle_shards();
    job = load(id, false);
  }
  if (job && job->cancel_requested) {
    std::lock_guard lock(cancel_mutex_);
    cancel_seen_[id] = {std::chrono::steady_clock::now(), true};
  }
  if (job && job->shards_total > 0) {
    // The parent's running shards were asked to stop by settle_shards: this node knows it now,
    // not only when its NOTIFY comes back (cancel_requested answers from what it has seen).
    const PgResult running = pool_.exec(
        "SELECT id FROM jobs WHERE parent = $1 AND status = 'running' AND cancel_requested", {id});
    std::lock_guard lock(cancel_mutex_);
    for (int r = 0; r < running.rows(); ++r) cancel_seen_[running.text(r, 0)] = {std::chrono::steady_clock::now(), true};
  }
  return job;
}

bool PgJobStore::requeue(const std::string& id, int attempt) {
  const PgResult rows = pool_.exec(
      "WITH u AS (UPDATE jobs SET status = 'queued', progress = 0, started_at = NULL, lease_expires_at = NULL "
      "WHERE id = $1 AND status = 'running' AND NOT cancel_requested AND ($2::int = 0 OR attempts = $2::int) "
      "RETURNING id) SELECT pg_notify($3, 'q') FROM u",
      {id, attempt, channel_});
  if (rows.rows() > 0) {
    std::lock_guard lock(cancel_mutex_);
    cancel_seen_.erase(id);
    return true;
  }
  end_if_cancel_requested(id, attempt);
  return false;
}

bool PgJobStore::requeue_for(const std::string& id, int attempt, const RequeueReason& why) {
  const nlohmann::json record{{"reason", why.reason}, {"detail", why.detail}, {"attempt", attempt}};
  const PgResult rows = pool_.exec(
      "WITH u AS (UPDATE jobs SET status = 'queued', progress = 0, started_at = NULL, lease_expires_at = NULL, "
      "requeued = $4, spared_attempts = spared_attempts + $5::int "
      "WHERE id = $1 AND status = 'running' AND NOT cancel_requested AND ($2::int = 0 OR attempts = $2::int) "
      "RETURNING id) SELECT pg_notify($3, 'q') FROM u",
      {id, attempt, channel_, record.dump(), why.spare_attempt ? 1 : 0});
  if (rows.rows() > 0) {
    std::lock_guard lock(cancel_mutex_);
    cancel_seen_.erase(id);
    return true;
  }
  end_if_cancel_requested(id, attempt);
  return false;
}

bool PgJobStore::cancel_requested(const std::string& id) const {
  // Checked at every progress report: answered from what NOTIFY told this node, with a query at
  // most every 250 ms per job in case a notification was missed (a reconnect).
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard lock(cancel_mutex_);
    const auto it = cancel_seen_.find(id);
    if (it != cancel_seen_.end() && (it->second.second || now - it->second.first < std::chrono::milliseconds(250))) {
      return it->second.second;
    }
  }
  const PgResult rows = pool_.exec("SELECT cancel_requested FROM jobs WHERE id = $1", {id});
  const bool requested = rows.rows() > 0 && rows.boolean(0, 0);
  std::lock_guard lock(cancel_mutex_);
  cancel_seen_[id] = {now, requested};
  return requested;
}

std::size_t PgJobStore::renew_leases(const std::vector<JobLease>& held) {
  if (held.empty()) return 0;
  std::string ids = "{", attempts = "{";
  for (std::size_t i = 0; i < held.size(); ++i) {
    ids += (i ? "," : "") + ("\"" + held[i].id + "\"");
    attempts += (i ? "," : "") + std::to_string(held[i].attempt);
  }
  ids += "}";
  attempts += "}";
  const PgResult rows = pool_.exec(
      "UPDATE jobs SET lease_expires_at = clock_timestamp() + make_interval(secs => $1::double precision) "
      "WHERE status = 'running' AND node = $2 "
      "AND (id, attempts) IN (SELECT * FROM unnest($3::text[], $4::int[]))",
      {lease_seconds(lease_), node_, ids, attempts});
  return static_cast<std::size_t>(rows.affected());
}

std::size_t PgJobStore::requeue_expired() {
  // Any node may run this; two at once take turns on the row locks and the second finds the
  // rows no longer running. A cancel requested of a job whose node is gone ends it.
  pool_.exec(
      "WITH u AS (UPDATE jobs SET status = 'cancelled', finished_at = $1, lease_expires_at = NULL "
      "WHERE status = 'running' AND cancel_requested AND lease_expires_at < clock_timestamp() RETURNING id) "
      "SELECT pg_notify($2, 'e:' || id) FROM u",
      {utc_now_rfc3339(), channel_});
  fail_poison("status = 'running' AND lease_expires_at < clock_timestamp()", {},
              "the loss of its lease (its worker stopped renewing it)");
  const PgResult rows = pool_.exec(
      "WITH u AS (UPDATE jobs SET status = 'queued', progress = 0, started_at = NULL, lease_expires_at = NULL "
      "WHERE status = 'running' AND lease_expires_at < clock_timestamp() RETURNING id) "
      "SELECT pg_notify($1, 'q') FROM u",
      {channel_});
  settle_shards();  // also repairs a settle that a node's death cut off
  return static_cast<std::size_t>(rows.rows());
}

std::size_t PgJobStore::queue_depth() const {
  return static_cast<std::size_t>(pool_.exec("SELECT COUNT(*) FROM jobs WHERE status = 'queued'").int64(0, 0));
}

std::map<std::pair<std::string, std::string>, std::size_t> PgJobStore::count_by_kind_and_status() const {
  std::map<std::pair<std::string, std::string>, std::size_t> counts;
  const PgResult rows = pool_.exec("SELECT kind, status, COUNT(*) FROM jobs GROUP BY kind, status");
  for (int r = 0; r < rows.rows(); ++r) {
    counts[{rows.text(r, 0), rows.text(r, 1)}] = static_cast<std::size_t>(rows.int64(r, 2));
  }
  return counts;
}

std::map<std::string, std::size_t> PgJobStore::count_by_status() const {
  std::map<std::string, std::size_t> counts;
  for (const std::string& status : job_statuses()) counts[status] = 0;
  const PgResult rows = pool_.exec("SELECT status, COUNT(*) FROM jobs GROUP BY status");
  for (int r = 0; r < rows.rows(); ++r) counts[rows.text(r, 0)] = static_cast<std::size_t>(rows.int64(r, 1));
  return counts;
}

int PgJobStore::schema_version() const {
  return static_cast<int>(pool_.exec("SELECT COALESCE(MAX(version), 0) FROM schema_version").int64(0, 0));
}

StoreHealth PgJobStore::health() const {
  StoreHealth health{"postgresql", false, location_, "", ""};
  try {
    health.reachable = pool_.exec("SELECT 1").rows() == 1;
  } catch (const std::exception& e) {
    health.detail += std::string(": ") + e.what();
  }
  return health;
}

std::size_t PgJobStore::subscribe(std::function<void(const StoreEvent&)> listener) {
  std::lock_guard lock(listeners_mutex_);
  const std::size_t id = next_subscription_++;
  listeners_[id] = std::move(listener);
  return id;
}

void PgJobStore::unsubscribe(std::size_t subscription) {
  std::lock_guard lock(listeners_mutex_);
  listeners_.erase(subscription);
}

void PgJobStore::dispatch(const StoreEvent& event) {
  std::lock_guard lock(listeners_mutex_);
  for (const auto& [id, listener] : listeners_) {
    try {
      listener(event);
    } catch (...) {
      // One listener's failure is not the others'.
    }
  }
}

void PgJobStore::on_notification(const std::string& payload) {
  StoreEvent event;
  if (payload == "q") {
    event.type = StoreEvent::Type::job_queued;
  } else if (payload == "x") {
    event.type = StoreEvent::Type::cache_cleared;
  } else if (payload.size() > 2 && payload[1] == ':') {
    event.job_id = payload.substr(2);
    switch (payload[0]) {
      case 'c': event.type = StoreEvent::Type::job_changed; break;
      case 'e': event.type = StoreEvent::Type::job_ended; break;
      case 'k': {
        std::lock_guard lock(cancel_mutex_);
        cancel_seen_[event.job_id] = {std::chrono::steady_clock::now(), true};
        event.type = StoreEvent::Type::job_changed;
        break;
      }
      default: return;
    }
  } else {
    return;
  }
  dispatch(event);
}

void PgJobStore::listen_loop() {
  auto backoff = std::chrono::milliseconds(100);
  while (!stopping_) {
    if (!listener_connection_ || !listener_connection_->ok()) {
      listener_connection_.reset();
      listening_ = false;
      try {
        listener_connection_ = open_listener();
        listening_ = true;
        backoff = std::chrono::milliseconds(100);
        std::cerr << "aeroresp-server: node " + node_ + " listening on " + location_ + " again\n";
        dispatch({StoreEvent::Type::reconnected, ""});  // what was queued meanwhile
      } catch (const std::exception& e) {
        pollfd wake{wake_fd_, POLLIN, 0};
        ::poll(&wake, 1, static_cast<int>(backoff.count()));
        backoff = std::min(backoff * 2, std::chrono::milliseconds(5000));
        continue;
      }
    }
    std::array<pollfd, 2> fds{{{listener_connection_->socket(), POLLIN, 0}, {wake_fd_, POLLIN, 0}}};
    const int ready = ::poll(fds.data(), fds.size(), 5000);
    if (stopping_) break;
    if (ready <= 0 && !(fds[0].revents & POLLIN)) {
      // Quiet: make sure the connection is still there (a dead peer may send nothing).
      try {
        listener_connection_->exec("SELECT 1");
      } catch (const std::exception&) {
        listener_connection_.reset();
      }
      continue;
    }
    PGconn* conn = listener_connection_->handle();
    if (PQconsumeInput(conn) == 0 || PQstatus(conn) != CONNECTION_OK) {
      std::cerr << "aeroresp-server: node " + node_ + " lost its PostgreSQL listener connection; reconnecting\n";
      listener_connection_.reset();
      continue;
    }
    while (PGnotify* n = PQnotifies(conn)) {
      const std::string payload = n->extra != nullptr ? n->extra : "";
      PQfreemem(n);
      on_notification(payload);
    }
  }
  listening_ = false;
}

std::unique_ptr<CacheStore> PgJobStore::open_cache(std::int64_t limit_bytes) {
  return std::make_unique<PgResultCache>(*this, limit_bytes);
}

}  // namespace aeroresp::server
