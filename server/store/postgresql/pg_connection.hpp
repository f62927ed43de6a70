#pragma once
// A thin RAII layer over libpq (Debian's libpq5) for the PostgreSQL store: one
// connection (PgConnection), query results (PgResult) and a fixed pool of connections per node
// (PgPool) that reconnects with exponential backoff. A connection that is lost (the server
// restarted, the network dropped) throws StoreUnavailable, which callers treat as an outage of
// the queue: the HTTP routes answer 503, workers retry; nothing exits. Any other failure (a
// constraint, bad SQL) is PgError with its SQLSTATE.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "server/store/job_store.hpp"

struct pg_conn;
struct pg_result;

namespace aeroresp::server {

class PgError : public std::runtime_error {
 public:
  PgError(std::string sqlstate, const std::string& message)
      : std::runtime_error(message), sqlstate_(std::move(sqlstate)) {}
  const std::string& sqlstate() const noexcept { return sqlstate_; }

 private:
  std::string sqlstate_;
};

// One query parameter: text (or NULL), or raw bytes for a bytea.
struct PgParam {
  std::optional<std::string> value;
  bool binary = false;

  PgParam() = default;  // NULL
  PgParam(std::nullopt_t) {}
  PgParam(std::string text) : value(std::move(text)) {}
  PgParam(const char* text) : value(std::string(text)) {}
  PgParam(std::string_view text) : value(std::string(text)) {}
  PgParam(std::int64_t number) : value(std::to_string(number)) {}
  PgParam(int number) : value(std::to_string(number)) {}
  PgParam(double number);
  PgParam(bool flag) : value(flag ? "true" : "false") {}
  static PgParam bytes(std::string_view raw) {
    PgParam p{std::string(raw)};
    p.binary = true;
    return p;
  }
  // Raw bytes for a bytea, not copied: `raw` must outlive the statement (a stored result, which
  // a copy would double in memory).
  static PgParam borrowed_bytes(const std::string& raw) {
    PgParam p;
    p.borrowed = &raw;
    p.binary = true;
    return p;
  }
  const std::string* borrowed = nullptr;
  template <typename T>
  PgParam(const std::optional<T>& maybe) {
    if (maybe) *this = PgParam(*maybe);
  }
};

class PgResult {
 public:
  explicit PgResult(pg_result* result) : result_(result) {}
  ~PgResult();
  PgResult(PgResult&& other) noexcept : result_(other.result_) { other.result_ = nullptr; }
  PgResult& operator=(PgResult&& other) noexcept;
  PgResult(const PgResult&) = delete;
  PgResult& operator=(const PgResult&) = delete;

  int rows() const;
  bool ok() const;  // the statement succeeded
  std::int64_t affected() const;  // rows changed by an INSERT/UPDATE/DELETE
  bool is_null(int row, int column) const;
  // Text-format results: the value as text ("" for NULL). Binary-format results: the raw bytes.
  std::string text(int row, int column) const;
  std::int64_t int64(int row, int column) const;
  double number(int row, int column) const;
  bool boolean(int row, int column) const;  // text format "t"/"f"

 private:
  pg_result* result_ = nullptr;
};

class PgConnection {
 public:
  // Connects at once; throws StoreUnavailable naming the server (never the password) and libpq's
  // reason when it cannot.
  explicit PgConnection(const std::string& conninfo);
  ~PgConnection();
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  // Runs one statement. binary_result asks for raw bytes (for bytea and text columns only).
  // Throws StoreUnavailable when the connection is lost, PgError for any other failure.
  PgResult exec(std::string_view sql, const std::vector<PgParam>& params = {}, bool binary_result = false);
  // Several statements without parameters (migrations), in the simple query protocol.
  void exec_script(const std::string& sql);
  // COPY … FROM STDIN: `sql` starts it, `feed` sends the data through the function it is given
  // (in pieces, as it reads them), then the copy ends. An exception from `feed` aborts the copy
  // and passes on; the server's errors throw as exec's do.
  using CopySend = std::function<void(std::string_view)>;
  void copy_in(std::string_view sql, const std::function<void(const CopySend&)>& feed);
  bool ok() const;
  pg_conn* handle() const noexcept { return conn_; }
  int socket() const;

 private:
  // Throws what a failed result means: StoreUnavailable, StorageFull or PgError.
  [[noreturn]] void raise(pg_result* raw) const;
  pg_conn* conn_ = nullptr;
};

// "host=… port=… dbname=… user=…" of a connection URL, for messages and /v1/health; empty when
// libpq cannot parse it. Throws std::invalid_argument with libpq's reason for a malformed URL.
std::string describe_conninfo(const std::string& conninfo);

// A fixed set of connections, each used by one thread at a time. A connection found lost is
// reopened on its next use; while reopening fails, attempts are spaced by a backoff that doubles
// from 100 ms to 2 s, and callers get StoreUnavailable at once in between (no pile-up of
// threads in connect timeouts).
class PgPool {
 public:
  PgPool(std::string conninfo, int size, std::chrono::milliseconds acquire_timeout = std::chrono::seconds(10));
  ~PgPool();

  class Handle {
   public:
    Handle(PgPool& pool, std::size_t slot) : pool_(&pool), slot_(slot) {}
    ~Handle();
    Handle(Handle&& other) noexcept : pool_(other.pool_), slot_(other.slot_) { other.pool_ = nullptr; }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle& operator=(Handle&&) = delete;
    PgConnection& operator*() const;
    PgConnection* operator->() const { return &**this; }

   private:
    PgPool* pool_;
    std::size_t slot_;
  };

  // A connected connection, or StoreUnavailable.
  Handle acquire();
  // acquire() then exec(); a connection lost before the statement was sent is retried once on a
  // fresh connection (the statement had not run), so a restart costs one call, not an error.
  PgResult exec(std::string_view sql, const std::vector<PgParam>& params = {}, bool binary_result = false);

  const std::string& conninfo() const noexcept { return conninfo_; }
  int size() const noexcept { return static_cast<int>(slots_.size()); }
  std::int64_t reconnects() const;

 private:
  void release(std::size_t slot);
  void drop_idle();
  void connect_slot(std::size_t slot, std::unique_lock<std::mutex>& lock);

  std::string conninfo_;
  std::chrono::milliseconds acquire_timeout_;
  mutable std::mutex mutex_;
  std::condition_variable free_cv_;
  std::vector<std::unique_ptr<PgConnection>> slots_;
  std::vector<bool> in_use_;
  std::chrono::steady_clock::time_point next_connect_attempt_{};
  std::chrono::milliseconds backoff_{0};
  std::string last_error_;
  std::int64_t reconnects_ = 0;
};

}  // namespace aeroresp::server
