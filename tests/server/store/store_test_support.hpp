#pragma once
// Which store backend the server-side tests run against. SQLite by default, in a
// temporary directory. PostgreSQL when AERORESP_TEST_STORE=postgresql — the ctest entries named
// "postgresql.*" set it — in a fresh schema of the cluster at AERORESP_TEST_PG_URL (started by
// scripts/pg-test-cluster), dropped afterwards; such a test skips when no cluster is given.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "server/store/job_store.hpp"
#include "server/store/postgresql/pg_connection.hpp"
#include "server/store/postgresql/pg_job_store.hpp"
#include "server/store/sqlite/sqlite_job_store.hpp"

namespace aeroresp::server {

inline bool testing_postgresql() {
  const char* store = std::getenv("AERORESP_TEST_STORE");
  return store != nullptr && std::string(store) == "postgresql";
}

inline std::optional<std::string> test_pg_url() {
  const char* url = std::getenv("AERORESP_TEST_PG_URL");
  if (url == nullptr || *url == '\0') return std::nullopt;
  return std::string(url);
}

inline std::string random_suffix() {
  std::random_device device;
  char text[24];
  std::snprintf(text, sizeof text, "%08x%08x", device(), device());
  return text;
}

// A schema of its own in the test cluster; the admin connection's search_path is set to it, so
// tests read and poke the store's tables unqualified.
class TestPgSchema {
 public:
  explicit TestPgSchema(const std::string& base_url) : base_url_(base_url), name_("t_" + random_suffix()) {
    admin_ = std::make_unique<PgConnection>(base_url_);
    admin_->exec("CREATE SCHEMA " + name_);
    admin_->exec("SET search_path TO " + name_);
  }
  ~TestPgSchema() {
    try {
      if (admin_ && admin_->ok()) admin_->exec("DROP SCHEMA " + name_ + " CASCADE");
    } catch (...) {
    }
  }
  TestPgSchema(const TestPgSchema&) = delete;
  TestPgSchema& operator=(const TestPgSchema&) = delete;

  std::string url() const {
    return base_url_ + (base_url_.find('?') == std::string::npos ? "?" : "&") + "options=-csearch_path%3D" + name_;
  }
  const std::string& name() const { return name_; }
  PgConnection& admin() { return *admin_; }

 private:
  std::string base_url_;
  std::string name_;
  std::unique_ptr<PgConnection> admin_;
};

// The store location of one test: a directory for the SQLite file, or a PostgreSQL schema.
class TestStore {
 public:
  TestStore() {
    dir_ = std::filesystem::temp_directory_path() /
           ("aeroresp-store-test-" + std::to_string(::getpid()) + "-" + random_suffix());
    std::filesystem::create_directories(dir_);
    if (testing_postgresql()) {
      if (const std::optional<std::string> url = test_pg_url()) {
        pg_ = std::make_unique<TestPgSchema>(*url);
      } else {
        skip_reason_ = "AERORESP_TEST_STORE=postgresql but no AERORESP_TEST_PG_URL (scripts/pg-test-cluster)";
      }
    }
  }
  ~TestStore() {
    pg_.reset();
    std::error_code ignored;
    std::filesystem::permissions(dir_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ignored);
    std::filesystem::remove_all(dir_, ignored);
  }
  TestStore(const TestStore&) = delete;
  TestStore& operator=(const TestStore&) = delete;

  // Non-empty: the test cannot run here (GTEST_SKIP with it).
  const std::string& skip_reason() const { return skip_reason_; }
  bool postgresql() const { return pg_ != nullptr; }
  TestPgSchema& pg() { return *pg_; }
  const std::filesystem::path& dir() const { return dir_; }
  std::string sqlite_path() const { return (dir_ / "jobs.db").string(); }
  std::string location() const { return pg_ ? pg_->url() : sqlite_path(); }

  // Node "test-node" unless the options name one.
  std::unique_ptr<JobStore> open(StoreOptions options = {}) const {
    if (options.node.empty()) options.node = "test-node";
    if (pg_) return std::make_unique<PgJobStore>(pg_->url(), options);
    return std::make_unique<SqliteJobStore>(sqlite_path(), options);
  }

 private:
  std::filesystem::path dir_;
  std::unique_ptr<TestPgSchema> pg_;
  std::string skip_reason_;
};

}  // namespace aeroresp::server
