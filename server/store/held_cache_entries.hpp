#pragma once
// HeldCacheEntries: cache entries this process holds in memory, bounded in bytes, the least
// recently used leaving first. Named for what it holds: entries already in hand (read back from
// a cache's table, or sent by the supervisor to a worker), in front of the cache that decides
// every hit or miss; not a cache of its own (it never stores, counts no misses, knows no table).
// Its owners: SqliteResultCache and PgResultCache (the entries read back, in front of their
// table) and the worker process (the entries it was sent, server/worker/worker_main.cpp).
//
// A value type without a lock: the owner keeps it under its own mutex. An entry's size is its
// bytes plus its material; the total never passes the bound: an entry larger than the bound is
// not held, and holding one sends the least recently used out until the total fits. Holding a
// key again replaces its entry (the old one leaves first, also when the new one is too large to
// be held), and remove / clear take entries out (what the table evicted, replaced or cleared).

#include <cstdint>
#include <list>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

namespace aeroresp::server {

struct HeldCacheEntry {
  std::string material;  // compared on every find, so a hash collision is never served
  std::string bytes;
  std::string checksum;  // stored_checksum of the bytes when they were read back (empty if not kept)
  std::int64_t touched_ms = 0;  // when the owner last told its table of a hit on this entry

  // A hit held in memory tells the table at most this often, so the table's least-recently-used
  // order (its eviction) still sees the entries in use without a write per lookup.
  static constexpr std::int64_t kTellTableEveryMs = 10000;
  // True, and touched_ms set to now, when the table is due to be told of a hit at now_ms.
  bool tell_table_due(std::int64_t now_ms);
};

class HeldCacheEntries {
 public:
  // The backends' bound: `asked_bytes` when >= 0, else the smaller of the cache's limit and 64 MiB.
  static std::int64_t bound_for(std::int64_t asked_bytes, std::int64_t cache_limit_bytes);
  // Bytes an entry counts for: its bytes and its material.
  static std::int64_t size_of(const HeldCacheEntry& entry);

  explicit HeldCacheEntries(std::int64_t bound_bytes) : bound_(bound_bytes) {}

  // The entry held under `key` with this material, made the most recent and counted as a hit;
  // null when none is held (or the one held has other material). Valid until the next change.
  HeldCacheEntry* find(const std::string& key, std::string_view material);
  // Holds `entry` under `key` as the most recent (see the header comment for the bound).
  void hold(const std::string& key, HeldCacheEntry entry);
  void remove(const std::string& key);
  void clear();

  std::int64_t entries() const { return static_cast<std::int64_t>(held_.size()); }
  std::int64_t bytes() const { return total_; }  // the sum of size_of over the entries held
  std::int64_t hits() const { return hits_; }    // finds answered, since construction
  std::int64_t bound_bytes() const { return bound_; }

 private:
  std::int64_t bound_;
  std::list<std::string> order_;  // keys, most recently used first
  std::unordered_map<std::string, std::pair<HeldCacheEntry, std::list<std::string>::iterator>> held_;
  std::int64_t total_ = 0, hits_ = 0;
};

}  // namespace aeroresp::server
