#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "server/store/result_cache.hpp"
#include "server/store/stored_checksum.hpp"

namespace aeroresp::server {

std::string cache_key(std::string_view kind, std::string_view key_material) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a offset basis
  for (const char c : key_material) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;  // FNV prime
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return std::string(kind) + ":" + hex;
}

namespace {
CacheStore::HeldLookup held_lookup_of(std::optional<std::string> bytes, std::string_view held) {
  CacheStore::HeldLookup found;
  if (!bytes) return found;
  found.hit = true;
  found.checksum = stored_checksum(*bytes);
  if (!held.empty() && held == found.checksum) {
    found.same = true;
  } else {
    found.bytes = std::move(*bytes);
  }
  return found;
}
}  // namespace

std::int64_t CacheWithHeldEntries::memory_entries() const {
  std::lock_guard lock(mutex_);
  return memory_.entries();
}

std::int64_t CacheWithHeldEntries::memory_bytes() const {
  std::lock_guard lock(mutex_);
  return memory_.bytes();
}

std::int64_t CacheWithHeldEntries::memory_hits() const {
  std::lock_guard lock(mutex_);
  return memory_.hits();
}

void CacheWithHeldEntries::fill_process_stats(ResultCacheStats& s) const {
  s.limit_bytes = limit_bytes_;
  s.hits = hits_;
  s.misses = misses_;
  s.stores = stores_;
  s.evictions = evictions_;
  s.memory_bytes = memory_.bytes();
}

CacheStore::HeldLookup CacheStore::find_held(std::string_view kind, std::string_view key_material,
                                             std::string_view held) {
  return held_lookup_of(find(kind, key_material), held);
}

CacheStore::HeldLookup find_held(api::ResultCache& cache, std::string_view kind, std::string_view key_material,
                                 std::string_view held) {
  if (auto* store = dynamic_cast<CacheStore*>(&cache)) return store->find_held(kind, key_material, held);
  return held_lookup_of(cache.find(kind, key_material), held);
}

}  // namespace aeroresp::server
