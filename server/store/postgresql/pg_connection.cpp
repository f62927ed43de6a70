#include "server/store/postgresql/pg_connection.hpp"

#include <libpq-fe.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace aeroresp::server {
namespace {

std::string trimmed_error(const PGconn* conn) {
  std::string message = conn != nullptr ? PQerrorMessage(conn) : "out of memory";
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  // libpq puts each attempted address on a line: keep them on one.
  std::replace(message.begin(), message.end(), '\n', ';');
  return message;
}

}  // namespace

PgParam::PgParam(double number) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", number);
  value = text;
}

PgResult::~PgResult() {
  if (result_ != nullptr) PQclear(result_);
}

PgResult& PgResult::operator=(PgResult&& other) noexcept {
  if (this != &other) {
    if (result_ != nullptr) PQclear(result_);
    result_ = other.result_;
    other.result_ = nullptr;
  }
  return *this;
}

int PgResult::rows() const { return PQntuples(result_); }

bool PgResult::ok() const {
  const ExecStatusType status = result_ != nullptr ? PQresultStatus(result_) : PGRES_FATAL_ERROR;
  return status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK;
}

std::int64_t PgResult::affected() const {
  const char* text = PQcmdTuples(result_);
  return text == nullptr || *text == '\0' ? 0 : std::strtoll(text, nullptr, 10);
}

bool PgResult::is_null(int row, int column) const { return PQgetisnull(result_, row, column) != 0; }

std::string PgResult::text(int row, int column) const {
  if (is_null(row, column)) return {};
  return std::string(PQgetvalue(result_, row, column), static_cast<std::size_t>(PQgetlength(result_, row, column)));
}

std::int64_t PgResult::int64(int row, int column) const {
  if (is_null(row, column)) return 0;
  std::int64_t value = 0;
  const char* text = PQgetvalue(result_, row, column);
  std::from_chars(text, text + PQgetlength(result_, row, column), value);
  return value;
}

double PgResult::number(int row, int column) const {
  if (is_null(row, column)) return 0.0;
  return std::strtod(PQgetvalue(result_, row, column), nullptr);
}

bool PgResult::boolean(int row, int column) const {
  return !is_null(row, column) && PQgetvalue(result_, row, column)[0] == 't';
}

std::string describe_conninfo(const std::string& conninfo) {
  char* error = nullptr;
  PQconninfoOption* options = PQconninfoParse(conninfo.c_str(), &error);
  if (options == nullptr) {
    std::string reason = error != nullptr ? error : "cannot parse the connection string";
    if (error != nullptr) PQfreemem(error);
    while (!reason.empty() && reason.back() == '\n') reason.pop_back();
    throw std::invalid_argument(reason);
  }
  std::string host, port, dbname, user;
  for (PQconninfoOption* o = options; o->keyword != nullptr; ++o) {
    if (o->val == nullptr) continue;
    const std::string key = o->keyword;
    if (key == "host" || key == "hostaddr") host = o->val;
    if (key == "port") port = o->val;
    if (key == "dbname") dbname = o->val;
    if (key == "user") user = o->val;
  }
  PQconninfoFree(options);
  std::string text = "postgresql " + (user.empty() ? std::string() : user + "@") + (host.empty() ? "localhost" : host) +
                     (port.empty() ? std::string() : ":" + port) + "/" + dbname;
  return text;
}

PgConnection::PgConnection(const std::string& conninfo) {
  // A bounded connect: an unreachable host must fail, not hang (the URL's own connect_timeout,
  // processed after these, wins).
  const char* keywords[] = {"connect_timeout", "application_name", "dbname", nullptr};
  const char* values[] = {"5", "aeroresp-server", conninfo.c_str(), nullptr};
  conn_ = PQconnectdbParams(keywords, values, /*expand_dbname=*/1);
  if (conn_ == nullptr || PQstatus(conn_) != CONNECTION_OK) {
    const std::string reason = trimmed_error(conn_);
    if (conn_ != nullptr) PQfinish(conn_);
    conn_ = nullptr;
    std::string where;
    try {
      where = describe_conninfo(conninfo);
    } catch (const std::exception&) {
      where = "postgresql";
    }
    throw StoreUnavailable("cannot connect to " + where + ": " + reason);
  }
  // The server's messages are ours to log, not libpq's to print on stderr.
  PQsetNoticeProcessor(conn_, [](void*, const char*) {}, nullptr);
}

PgConnection::~PgConnection() {
  if (conn_ != nullptr) PQfinish(conn_);
}

bool PgConnection::ok() const { return conn_ != nullptr && PQstatus(conn_) == CONNECTION_OK; }

int PgConnection::socket() const { return PQsocket(conn_); }

void PgConnection::exec_script(const std::string& sql) {
  PgResult result(PQexec(conn_, sql.c_str()));
  if (PQstatus(conn_) != CONNECTION_OK) {
    throw StoreUnavailable("the PostgreSQL connection was lost: " + trimmed_error(conn_));
  }
  const std::string message = trimmed_error(conn_);
  if (!result.ok()) throw PgError("", "PostgreSQL: " + message);
}

PgResult PgConnection::exec(std::string_view sql, const std::vector<PgParam>& params, bool binary_result) {
  std::vector<const char*> values(params.size());
  std::vector<int> lengths(params.size());
  std::vector<int> formats(params.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string* value = params[i].borrowed != nullptr ? params[i].borrowed
                               : params[i].value           ? &*params[i].value
                                                           : nullptr;
    values[i] = value != nullptr ? value->data() : nullptr;
    lengths[i] = value != nullptr ? static_cast<int>(value->size()) : 0;
    formats[i] = params[i].binary ? 1 : 0;
  }
  const std::string statement(sql);
  PGresult* raw = PQexecParams(conn_, statement.c_str(), static_cast<int>(params.size()), nullptr, values.data(),
                               lengths.data(), formats.data(), binary_result ? 1 : 0);
  PgResult result(raw);
  const ExecStatusType status = raw != nullptr ? PQresultStatus(raw) : PGRES_FATAL_ERROR;
  if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK) return result;
  raise(raw);
}

void PgConnection::copy_in(std::string_view sql, const std::function<void(const CopySend&)>& feed) {
  const std::string statement(sql);
  {
    PGresult* raw = PQexec(conn_, statement.c_str());
    PgResult started(raw);
    if (raw == nullptr || PQresultStatus(raw) != PGRES_COPY_IN) raise(raw);
  }
  // The copy's end: its one result, then libpq's null.
  const auto finish = [this] {
    PGresult* raw = PQgetResult(conn_);
    PgResult ended(raw);
    const bool ok = raw != nullptr && PQresultStatus(raw) == PGRES_COMMAND_OK;
    while (PGresult* more = PQgetResult(conn_)) PQclear(more);
    if (!ok) raise(raw);
  };
  try {
    feed([this](std::string_view bytes) {
      if (PQputCopyData(conn_, bytes.data(), static_cast<int>(bytes.size())) != 1) {
        throw StoreUnavailable("the PostgreSQL connection was lost during a copy: " + trimmed_error(conn_));
      }
    });
  } catch (...) {
    if (PQputCopyEnd(conn_, "the data could not be read") == 1) {
      while (PGresult* more = PQgetResult(conn_)) PQclear(more);
    }
    throw;
  }
  if (PQputCopyEnd(conn_, nullptr) != 1) {
    throw StoreUnavailable("the PostgreSQL connection was lost during a copy: " + trimmed_error(conn_));
  }
  finish();
}

void PgConnection::raise(PGresult* raw) const {
  if (PQstatus(conn_) != CONNECTION_OK) {
    throw StoreUnavailable("the PostgreSQL connection was lost: " + trimmed_error(conn_));
  }
  const char* state = raw != nullptr ? PQresultErrorField(raw, PG_DIAG_SQLSTATE) : nullptr;
  std::string message = raw != nullptr ? PQresultErrorMessage(raw) : trimmed_error(conn_);
  while (!message.empty() && message.back() == '\n') message.pop_back();
  const std::string sqlstate = state != nullptr ? state : "";
  // Class 57 (operator intervention: admin shutdown, crash shutdown) and 08 (connection
  // exception) are the server going away, whatever the socket says yet.
  if (sqlstate.rfind("57", 0) == 0 || sqlstate.rfind("08", 0) == 0) {
    throw StoreUnavailable("PostgreSQL is unavailable: " + message);
  }
  // Class 53 (insufficient resources: disk full, out of memory, too many connections) passes:
  // the write is retried once the server has room again.
  if (sqlstate.rfind("53", 0) == 0) {
    std::string one_line = message;  // "ERROR: …\nHINT: …" on one line, for the health reason
    std::replace(one_line.begin(), one_line.end(), '\n', ' ');
    throw StorageFull(sqlstate, "PostgreSQL: " + one_line + " (SQLSTATE " + sqlstate + ")");
  }
  throw PgError(sqlstate, "PostgreSQL: " + message);
}

PgPool::PgPool(std::string conninfo, int size, std::chrono::milliseconds acquire_timeout)
    : conninfo_(std::move(conninfo)), acquire_timeout_(acquire_timeout) {
  const auto n = static_cast<std::size_t>(std::max(1, size));
  slots_.resize(n);
  in_use_.assign(n, false);
  // The first connection is opened now, so a wrong URL or an unreachable server fails at start.
  slots_[0] = std::make_unique<PgConnection>(conninfo_);
}

PgPool::~PgPool() = default;

PgPool::Handle::~Handle() {
  if (pool_ != nullptr) pool_->release(slot_);
}

PgConnection& PgPool::Handle::operator*() const { return *pool_->slots_[slot_]; }

void PgPool::release(std::size_t slot) {
  {
    std::lock_guard lock(mutex_);
    in_use_[slot] = false;
  }
  free_cv_.notify_one();
}

void PgPool::drop_idle() {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    if (!in_use_[i]) slots_[i].reset();
  }
}

std::int64_t PgPool::reconnects() const {
  std::lock_guard lock(mutex_);
  return reconnects_;
}

void PgPool::connect_slot(std::size_t slot, std::unique_lock<std::mutex>& lock) {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_connect_attempt_) {
    throw StoreUnavailable(last_error_.empty() ? "PostgreSQL is unavailable" : last_error_);
  }
  const bool had = slots_[slot] != nullptr;
  // Connect without the pool's lock (it can take seconds); the slot is ours meanwhile.
  lock.unlock();
  std::unique_ptr<PgConnection> fresh;
  std::string error;
  try {
    fresh = std::make_unique<PgConnection>(conninfo_);
  } catch (const StoreUnavailable& e) {
    error = e.what();
  }
  lock.lock();
  if (!fresh) {
    backoff_ = std::clamp(backoff_ * 2, std::chrono::milliseconds(100), std::chrono::milliseconds(2000));
    next_connect_attempt_ = std::chrono::steady_clock::now() + backoff_;
    last_error_ = error;
    throw StoreUnavailable(error);
  }
  backoff_ = std::chrono::milliseconds(0);
  next_connect_attempt_ = {};
  last_error_.clear();
  if (had) ++reconnects_;
  slots_[slot] = std::move(fresh);
}

PgPool::Handle PgPool::acquire() {
  std::unique_lock lock(mutex_);
  std::size_t slot = 0;
  const bool got = free_cv_.wait_for(lock, acquire_timeout_, [&] {
    // Prefer a slot that is already connected.
    std::optional<std::size_t> empty;
    for (std::size_t i = 0; i < in_use_.size(); ++i) {
      if (in_use_[i]) continue;
      if (slots_[i] && slots_[i]->ok()) {
        slot = i;
        return true;
      }
      if (!empty) empty = i;
    }
    if (empty) slot = *empty;
    return empty.has_value();
  });
  if (!got) {
    throw StoreUnavailable("all " + std::to_string(slots_.size()) + " PostgreSQL connections stayed busy for " +
                           std::to_string(acquire_timeout_.count()) + " ms");
  }
  in_use_[slot] = true;
  if (!slots_[slot] || !slots_[slot]->ok()) {
    try {
      connect_slot(slot, lock);
    } catch (...) {
      in_use_[slot] = false;
      lock.unlock();
      free_cv_.notify_one();
      throw;
    }
  }
  return Handle(*this, slot);
}

PgResult PgPool::exec(std::string_view sql, const std::vector<PgParam>& params, bool binary_result) {
  for (int round = 0;; ++round) {
    Handle connection = acquire();
    try {
      return connection->exec(sql, params, binary_result);
    } catch (const StoreUnavailable&) {
      // An idle connection whose server restarted fails on first use, and so do its idle
      // siblings: drop them all and try once more on a fresh one. (A claim whose reply was lost
      // is held by no worker, so its lease runs out and it runs again.)
      drop_idle();
      if (round > 0) throw;
    }
  }
}

}  // namespace aeroresp::server
