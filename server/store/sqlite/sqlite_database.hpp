#pragma once
// A thin RAII layer over the SQLite C API for the job store: one connection (Database), prepared
// statements (Statement) and write transactions (Transaction). Every failing sqlite3 call throws
// DatabaseError carrying the result code, so a full disk or a read-only directory reaches the
// caller as a message naming the file and the cause instead of a silent bad state.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>

struct sqlite3;
struct sqlite3_stmt;
struct sqlite3_blob;

namespace aeroresp::server {

class DatabaseError : public std::runtime_error {
 public:
  DatabaseError(int code, const std::string& message);
  // The (extended) sqlite result code, e.g. SQLITE_CANTOPEN, SQLITE_FULL, SQLITE_READONLY.
  int code() const noexcept { return code_; }

 private:
  int code_;
};

struct DatabaseOptions {
  int busy_timeout_ms = 5000;  // waits for other processes' locks instead of failing with BUSY
  bool create = true;          // create the file when missing
};

class Database {
 public:
  // Opens (or creates) the file and sets journal_mode=WAL, synchronous=FULL, foreign_keys=ON
  // and the busy timeout. Throws DatabaseError when the file cannot be opened or WAL refused.
  explicit Database(const std::string& path, const DatabaseOptions& options = {});
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;

  // Runs one or more statements without results (DDL, PRAGMAs).
  void exec(const std::string& sql);
  // Runs one statement without results (BEGIN, COMMIT) as a Statement, so a connection that keeps
  // its statements prepares it once; errors name the statement as exec's do.
  void run(std::string_view sql);
  // From now on a Statement on this connection reuses a prepared statement of the same SQL that
  // is not in use (reset, bindings cleared) and gives it back when it is destroyed, so the
  // store's fixed statements are parsed once, not on every call (parsing was a tenth of a
  // job's round trip). At most kKeptStatements are kept. The connection must be used by one
  // thread at a time, as it already is.
  void keep_prepared_statements();
  static constexpr std::size_t kKeptStatements = 64;
  // Runs a query whose first row's first column is text (e.g. "PRAGMA journal_mode").
  std::string query_text(const std::string& sql);
  // "ok" when PRAGMA integrity_check finds nothing; otherwise its first complaint.
  std::string integrity_check();

  std::int64_t changes() const;  // rows changed by the last INSERT/UPDATE/DELETE
  const std::string& path() const noexcept { return path_; }
  sqlite3* handle() const noexcept { return db_; }

  // Throws DatabaseError(code, context + ": " + sqlite's message) for a failed call.
  [[noreturn]] void throw_error(int code, std::string_view context) const;

 private:
  friend class Statement;
  sqlite3_stmt* take_prepared(std::string_view sql);  // nullptr: prepare one
  void give_back(sqlite3_stmt* statement);              // reset; kept or finalized
  void finalize_kept();

  sqlite3* db_ = nullptr;
  std::string path_;
  bool keep_statements_ = false;
  std::unordered_map<std::string, sqlite3_stmt*> kept_;  // by SQL text, not in use
};

class Statement {
 public:
  Statement(Database& db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement(Statement&&) noexcept;
  Statement& operator=(Statement&&) noexcept;

  // Parameters are 1-based, as in sqlite3_bind_*. Text is copied (SQLITE_TRANSIENT).
  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value);
  Statement& bind(int index, std::string_view value);
  Statement& bind(int index, const char* value) { return bind(index, std::string_view(value)); }
  Statement& bind(int index, const std::string& value) {
    return bind(index, std::string_view(value));
  }
  Statement& bind_blob(int index, std::string_view bytes);
  // Text not copied (SQLITE_STATIC): it must outlive the statement's run (a stored result, which a
  // copy would double in memory).
  Statement& bind_static(int index, std::string_view value);
  Statement& bind_null(int index);

  // True when a row is available, false when the statement is done; throws on error.
  bool step();
  // Steps to completion, for statements that return no rows.
  void run();
  // Ready to run again: rewinds and clears bindings.
  void reset();

  // step() to completion with errors named by `context` (Database::run).
  void run_named(std::string_view context);

  // Columns are 0-based, as in sqlite3_column_*.
  bool is_null(int column) const;
  std::int64_t column_int64(int column) const;
  double column_double(int column) const;
  std::string column_text(int column) const;  // "" for NULL
  std::string column_blob(int column) const;  // the bytes; "" for NULL

 private:
  void release();

  Database* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  bool kept_ = false;  // taken from (and given back to) the connection's kept statements
};

// BEGIN IMMEDIATE takes the write lock up front, so a transaction that reads and then writes
// cannot fail half-way with SQLITE_BUSY when another connection writes first.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();  // rolls back unless commit() succeeded
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace aeroresp::server
