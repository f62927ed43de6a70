#pragma once
// The cache as an SQLite table (cache_entries, created by the job store's migration 2) in the
// service's database file, on a connection of its own (see server/store/result_cache.hpp).
//
// The cache's writes use synchronous=NORMAL: losing the last entries in a power cut costs a
// recomputation, never a wrong answer, so they need not pay the job table's fsync.
//
// Entries read back (and found intact) are kept in a bounded LRU in memory in front of the
// table, so a hit on an entry in use costs neither a read of its pages (megabytes of overflow
// pages for a band's prepared kernels) nor a checksum; the table's last_used is told of such
// hits at most every 10 s. An entry only stored is not kept: its first hit reads it back and
// checks it. An entry the table evicts or replaces, and a clear, leave the memory too.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/store/result_cache.hpp"
#include "server/store/sqlite/sqlite_database.hpp"

namespace aeroresp::server {

class SqliteResultCache final : public CacheWithHeldEntries {
 public:
  // The database must already hold the cache_entries table (open a SqliteJobStore on it first).
  // limit_bytes <= 0 disables storing (every lookup misses). The memory in front holds at most
  // memory_bytes (default: the smaller of the limit and 64 MiB).
  SqliteResultCache(const std::string& database_path, std::int64_t limit_bytes, std::int64_t memory_bytes = -1);

  std::optional<std::string> find(std::string_view kind, std::string_view key_material) override;
  HeldLookup find_held(std::string_view kind, std::string_view key_material, std::string_view held) override;
  // An entry larger than the limit is not stored. Errors (a full disk) are swallowed.
  void store(std::string_view kind, std::string_view key_material, std::string_view bytes) override;

  ResultCacheStats stats() const override;
  std::vector<ResultCacheEntry> entries(int limit = 100) const override;
  std::int64_t clear() override;

 private:
  void evict_to(std::int64_t target_bytes);

  mutable Database db_;  // under mutex_, as the memory (which keeps the checksum stored with the bytes)
  std::int64_t total_bytes_ = 0;
};

}  // namespace aeroresp::server
