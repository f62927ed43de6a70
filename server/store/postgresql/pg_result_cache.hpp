#pragma once
// The cache in PostgreSQL: one cache_entries table shared by every node, so an
// impulse response computed on one node is found by all, with a bounded in-memory LRU per node
// in front of it (a hit there costs no round trip). The table's total size is bounded across
// nodes: after a store, the least recently used rows beyond the limit are deleted, whichever
// node wrote them. A memory copy of a row another node evicted stays correct (entries are
// content-addressed and compared by their material); a clear (DELETE /v1/cache) empties the
// table and, through NOTIFY, every node's memory.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "server/store/result_cache.hpp"

namespace aeroresp::server {

class PgJobStore;

class PgResultCache final : public CacheWithHeldEntries {
 public:
  // limit_bytes bounds the shared table (every node should be given the same); the memory
  // in front holds at most memory_bytes (default: the smaller of the limit and 64 MiB).
  PgResultCache(PgJobStore& store, std::int64_t limit_bytes, std::int64_t memory_bytes = -1);
  ~PgResultCache() override;
  PgResultCache(const PgResultCache&) = delete;
  PgResultCache& operator=(const PgResultCache&) = delete;

  std::optional<std::string> find(std::string_view kind, std::string_view key_material) override;
  void store(std::string_view kind, std::string_view key_material, std::string_view bytes) override;
  ResultCacheStats stats() const override;
  std::vector<ResultCacheEntry> entries(int limit = 100) const override;
  std::int64_t clear() override;

 private:
  void forget_all();

  PgJobStore& store_;
  std::size_t subscription_ = 0;
  // The memory (this node's) holds the entries read back and stored, without their checksum.
};

}  // namespace aeroresp::server
