#pragma once
// The impulse-response / growth-function cache (docs/design.md), behind one interface for both store
// backends: SqliteResultCache (server/store/sqlite/sqlite_result_cache.*, a table in the service's
// SQLite file) and PgResultCache (server/store/postgresql/pg_result_cache.*, a table in PostgreSQL shared by every
// node, with a bounded in-memory LRU per node in front). Entries are content-addressed: the key
// is the kind plus a 64-bit FNV-1a hash of the canonical material, and the material itself is
// stored and compared, so neither a hash collision nor a changed vehicle can return someone
// else's bytes. When the stored bytes pass the size limit the least recently used entries go
// first. A cache that cannot write only costs recomputation: errors never fail a job.

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/jobs/job_context.hpp"
#include "server/store/held_cache_entries.hpp"

namespace aeroresp::server {

struct ResultCacheStats {
  std::int64_t entries = 0;
  std::int64_t bytes = 0;
  std::int64_t limit_bytes = 0;
  // Bytes of entries this process holds in memory in front of the table (bounded; read back).
  std::int64_t memory_bytes = 0;
  // Since this process opened the cache.
  std::int64_t hits = 0;
  std::int64_t misses = 0;
  std::int64_t stores = 0;
  std::int64_t evictions = 0;
};

struct ResultCacheEntry {
  std::string key;
  std::string kind;
  std::int64_t size = 0;
  std::int64_t hits = 0;
  std::string created_at;
  std::int64_t last_used_ms = 0;
};

// What the routes (GET/DELETE /v1/cache, /metrics) and the workers need of a cache.
class CacheStore : public api::ResultCache {
 public:
  virtual ResultCacheStats stats() const = 0;
  // Most recently used first.
  virtual std::vector<ResultCacheEntry> entries(int limit = 100) const = 0;
  // Removes every entry; returns how many there were.
  virtual std::int64_t clear() = 0;

  // find() for a caller that may hold the bytes already (a worker process keeps the entries it
  // was sent): `held` is the stored_checksum of its bytes, or empty. The same hit or miss as
  // find(), counted the same; on a hit whose bytes are the held ones the answer is `same` and no
  // bytes are copied. The default asks find() and hashes what it returns.
  struct HeldLookup {
    bool hit = false;
    bool same = false;     // a hit on the held bytes: `bytes` left empty
    std::string bytes;     // a hit on other bytes
    std::string checksum;  // a hit: stored_checksum of the entry's bytes
  };
  virtual HeldLookup find_held(std::string_view kind, std::string_view key_material, std::string_view held);
};

// What both backends keep in this process beside their table, under one mutex (which a backend
// takes for its own state too): the table's size limit, the counts since open, and the entries
// read back held in memory in front of the table (bounded: HeldCacheEntries::bound_for).
class CacheWithHeldEntries : public CacheStore {
 public:
  // The memory in front: entries and bytes held, lookups answered from it.
  std::int64_t memory_entries() const;
  std::int64_t memory_bytes() const;
  std::int64_t memory_hits() const;

 protected:
  CacheWithHeldEntries(std::int64_t limit_bytes, std::int64_t memory_bytes)
      : limit_bytes_(limit_bytes), memory_(HeldCacheEntries::bound_for(memory_bytes, limit_bytes)) {}
  // The limit, the counts and the memory's bytes into `s` (the table's own figures are the
  // backend's); under mutex_.
  void fill_process_stats(ResultCacheStats& s) const;

  mutable std::mutex mutex_;
  std::int64_t limit_bytes_;
  HeldCacheEntries memory_;  // under mutex_
  std::int64_t hits_ = 0, misses_ = 0, stores_ = 0, evictions_ = 0;
};

// find_held on any cache: the CacheStore's own, else find() and the bytes hashed here.
CacheStore::HeldLookup find_held(api::ResultCache& cache, std::string_view kind, std::string_view key_material,
                                 std::string_view held);

// "<kind>:<16 hex digits>" — the FNV-1a 64 hash of the material.
std::string cache_key(std::string_view kind, std::string_view key_material);

}  // namespace aeroresp::server
