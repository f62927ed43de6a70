#include "server/store/sqlite/sqlite_database.hpp"

#include <sqlite3.h>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

namespace aeroresp::server {

namespace {

std::string describe(int code, const char* message, int system_errno) {
  const std::string generic = sqlite3_errstr(code);
  std::string text = message != nullptr ? message : generic;
  text += " (";
  if (text != generic + " (") text += generic + ", ";
  text += "sqlite code " + std::to_string(code);
  // The OS error tells "permission denied" from "no space left" where sqlite only says
  // "unable to open" or "disk I/O error".
  if (system_errno != 0) {
    text += ", ";
    text += std::strerror(system_errno);
  }
  text += ")";
  return text;
}

// sqlite's "unable to open database file" (and the errno of its last fallback attempt) does
// not say why; the usual causes are a missing or unwritable directory, so name them.
std::string open_failure_hint(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path directory = fs::path(path).parent_path();
  if (directory.empty()) directory = ".";
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    return "directory '" + directory.string() + "' does not exist";
  }
  if (::access(directory.c_str(), W_OK | X_OK) != 0) {
    return "directory '" + directory.string() + "' is not writable: " + std::strerror(errno);
  }
  if (fs::exists(path, error) && ::access(path.c_str(), R_OK | W_OK) != 0) {
    return "file is not readable and writable: " + std::string(std::strerror(errno));
  }
  return {};
}

}  // namespace

DatabaseError::DatabaseError(int code, const std::string& message)
    : std::runtime_error(message), code_(code) {}

Database::Database(const std::string& path, const DatabaseOptions& options) : path_(path) {
  int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_FULLMUTEX;
  if (options.create) flags |= SQLITE_OPEN_CREATE;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    // sqlite allocates a handle even on failure; it only carries the message.
    const std::string message =
        describe(rc, db_ != nullptr ? sqlite3_errmsg(db_) : nullptr,
                 db_ != nullptr ? sqlite3_system_errno(db_) : 0);
    sqlite3_close(db_);
    db_ = nullptr;
    const std::string hint = (rc & 0xff) == SQLITE_CANTOPEN ? open_failure_hint(path) : "";
    throw DatabaseError(rc, "cannot open database '" + path + "': " + message +
                                (hint.empty() ? "" : "; " + hint));
  }
  sqlite3_extended_result_codes(db_, 1);
  try {
    sqlite3_busy_timeout(db_, options.busy_timeout_ms);
    // WAL lets readers proceed during a write; the mode is persistent in the file but the
    // reply tells whether the file system supports it (it does not on some network mounts).
    const std::string mode = query_text("PRAGMA journal_mode=WAL");
    if (mode != "wal") {
      throw DatabaseError(SQLITE_ERROR, "database '" + path +
                                            "': cannot enable WAL journal (got '" + mode + "')");
    }
    // FULL syncs the WAL on every commit: an accepted job survives a power cut.
    exec("PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON;");
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

Database::~Database() {
  finalize_kept();
  // sqlite3_close_v2 defers the close until outstanding statements are finalized.
  if (db_ != nullptr) sqlite3_close_v2(db_);
}

Database::Database(Database&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)),
      path_(std::move(other.path_)),
      keep_statements_(other.keep_statements_),
      kept_(std::move(other.kept_)) {
  other.kept_.clear();
}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    finalize_kept();
    if (db_ != nullptr) sqlite3_close_v2(db_);
    db_ = std::exchange(other.db_, nullptr);
    path_ = std::move(other.path_);
    keep_statements_ = other.keep_statements_;
    kept_ = std::move(other.kept_);
    other.kept_.clear();
  }
  return *this;
}

void Database::keep_prepared_statements() { keep_statements_ = true; }

sqlite3_stmt* Database::take_prepared(std::string_view sql) {
  if (!keep_statements_) return nullptr;
  const auto it = kept_.find(std::string(sql));
  if (it == kept_.end()) return nullptr;
  sqlite3_stmt* statement = it->second;
  kept_.erase(it);  // in use until given back: a second user of the same SQL prepares its own
  return statement;
}

void Database::give_back(sqlite3_stmt* statement) {
  sqlite3_reset(statement);  // returns the last step's error, already reported by step()
  sqlite3_clear_bindings(statement);
  if (kept_.size() < kKeptStatements && kept_.emplace(sqlite3_sql(statement), statement).second) return;
  sqlite3_finalize(statement);
}

void Database::finalize_kept() {
  for (auto& [sql, statement] : kept_) sqlite3_finalize(statement);
  kept_.clear();
}

void Database::run(std::string_view sql) { Statement(*this, sql).run_named(sql); }

void Database::throw_error(int code, std::string_view context) const {
  std::string message = "database '" + path_ + "': ";
  message += context;
  message += ": ";
  message += describe(code, sqlite3_errmsg(db_), sqlite3_system_errno(db_));
  throw DatabaseError(code, message);
}

void Database::exec(const std::string& sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error);
  sqlite3_free(error);  // the same text is available from sqlite3_errmsg
  if (rc != SQLITE_OK) throw_error(rc, sql);
}

std::string Database::query_text(const std::string& sql) {
  Statement statement(*this, sql);
  if (!statement.step()) return {};
  return statement.column_text(0);
}

std::string Database::integrity_check() { return query_text("PRAGMA integrity_check"); }

std::int64_t Database::changes() const { return sqlite3_changes64(db_); }

Statement::Statement(Database& db, std::string_view sql) : db_(&db) {
  stmt_ = db.take_prepared(sql);
  kept_ = db.keep_statements_;
  if (stmt_ != nullptr) return;
  const int rc = sqlite3_prepare_v3(db.handle(), sql.data(), static_cast<int>(sql.size()),
                                    kept_ ? SQLITE_PREPARE_PERSISTENT : 0, &stmt_, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(stmt_);
    stmt_ = nullptr;
    db.throw_error(rc, "prepare '" + std::string(sql) + "'");
  }
  // SQL of several statements ("a; b") runs only its first: never kept under its whole text.
  if (kept_ && std::string_view(sqlite3_sql(stmt_)) != sql) kept_ = false;
}

void Statement::release() {
  if (stmt_ == nullptr) return;
  if (kept_) {
    db_->give_back(stmt_);
  } else {
    sqlite3_finalize(stmt_);
  }
  stmt_ = nullptr;
}

Statement::~Statement() { release(); }

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), stmt_(std::exchange(other.stmt_, nullptr)), kept_(other.kept_) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    release();
    db_ = other.db_;
    stmt_ = std::exchange(other.stmt_, nullptr);
    kept_ = other.kept_;
  }
  return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, value);
  if (rc != SQLITE_OK) db_->throw_error(rc, "bind parameter " + std::to_string(index));
  return *this;
}

Statement& Statement::bind(int index, double value) {
  const int rc = sqlite3_bind_double(stmt_, index, value);
  if (rc != SQLITE_OK) db_->throw_error(rc, "bind parameter " + std::to_string(index));
  return *this;
}

Statement& Statement::bind(int index, std::string_view value) {
  const int rc = sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT,
                                     SQLITE_UTF8);
  if (rc != SQLITE_OK) db_->throw_error(rc, "bind parameter " + std::to_string(index));
  return *this;
}

Statement& Statement::bind_static(int index, std::string_view value) {
  const int rc = sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_STATIC, SQLITE_UTF8);
  if (rc != SQLITE_OK) db_->throw_error(rc, "bind parameter " + std::to_string(index));
  return *this;
}

Statement& Statement::bind_blob(int index, std::string_view bytes) {
  const int rc = sqlite3_bind_blob64(stmt_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT);
  if (rc != SQLITE_OK) db_->throw_error(rc, "bind parameter " + std::to_string(index));
  return *this;
}

Statement& Statement::bind_null(int index) {
  const int rc = sqlite3_bind_null(stmt_, index);
  if (rc != SQLITE_OK) db_->throw_error(rc, "bind parameter " + std::to_string(index));
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_->throw_error(rc, std::string("step '") + sqlite3_sql(stmt_) + "'");
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::run_named(std::string_view context) {
  int rc;
  while ((rc = sqlite3_step(stmt_)) == SQLITE_ROW) {
  }
  if (rc != SQLITE_DONE) db_->throw_error(rc, context);
}

void Statement::reset() {
  sqlite3_reset(stmt_);  // returns the last step's error, already reported by step()
  sqlite3_clear_bindings(stmt_);
}

bool Statement::is_null(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

std::int64_t Statement::column_int64(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

double Statement::column_double(int column) const { return sqlite3_column_double(stmt_, column); }

std::string Statement::column_text(int column) const {
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  if (text == nullptr) return {};
  return std::string(text, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}

std::string Statement::column_blob(int column) const {
  const auto* bytes = static_cast<const char*>(sqlite3_column_blob(stmt_, column));
  if (bytes == nullptr) return {};
  return std::string(bytes, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)));
}

Transaction::Transaction(Database& db) : db_(db) { db_.run("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
  if (done_) return;
  // A destructor must not throw; a failed rollback leaves sqlite to roll back on close.
  sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  db_.run("COMMIT");
  done_ = true;
}

}  // namespace aeroresp::server
