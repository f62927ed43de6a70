#pragma once
// The cache as an SQLite table (cache_entries, created by the job store's migration 2) in the
// service's database file, on a connection of its own (see server/store/result_cache.hpp).
//
// The cache's writes use synchronous=NORMAL: losing the last entries in a power cut costs a
// recomputation, never a wrong answer, so they need not pay the job table's fsync.

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/store/result_cache.hpp"
#include "server/store/sqlite/sqlite_database.hpp"

namespace aeroresp::server {

class SqliteResultCache final : public CacheStore {
 public:
  // The database must already hold the cache_entries table (open a SqliteJobStore on it first).
  // limit_bytes <= 0 disables storing (every lookup misses).
  SqliteResultCache(const std::string& database_path, std::int64_t limit_bytes);

  std::optional<std::string> find(std::string_view kind, std::string_view key_material) override;
  // An entry larger than the limit is not stored. Errors (a full disk) are swallowed.
  void store(std::string_view kind, std::string_view key_material, std::string_view bytes) override;

  ResultCacheStats stats() const override;
  std::vector<ResultCacheEntry> entries(int limit = 100) const override;
  std::int64_t clear() override;

 private:
  void evict_to(std::int64_t target_bytes);

  mutable std::mutex mutex_;
  mutable Database db_;
  std::int64_t limit_bytes_;
  std::int64_t total_bytes_ = 0;
  std::int64_t hits_ = 0, misses_ = 0, stores_ = 0, evictions_ = 0;
};

}  // namespace aeroresp::server
