#include "server/store/postgresql/pg_result_cache.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

#include "server/store/postgresql/pg_job_store.hpp"
#include "server/store/stored_checksum.hpp"

namespace aeroresp::server {
namespace {

std::int64_t pg_cache_now_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

// A memory hit tells the shared table at most this often, so the table's LRU order still sees
// entries that one node keeps using without a round trip per lookup.
constexpr std::int64_t kTouchEveryMs = 10000;

}  // namespace

PgResultCache::PgResultCache(PgJobStore& store, std::int64_t limit_bytes, std::int64_t memory_bytes)
    : store_(store),
      limit_bytes_(limit_bytes),
      memory_limit_(memory_bytes >= 0 ? memory_bytes : std::min<std::int64_t>(limit_bytes, 64ll << 20)) {
  subscription_ = store_.subscribe([this](const StoreEvent& event) {
    if (event.type == StoreEvent::Type::cache_cleared) forget_all();
  });
}

PgResultCache::~PgResultCache() { store_.unsubscribe(subscription_); }

void PgResultCache::remember(const std::string& key, Cached entry) {
  const auto size = static_cast<std::int64_t>(entry.bytes.size() + entry.material.size());
  if (size > memory_limit_) return;
  if (auto it = memory_.find(key); it != memory_.end()) {
    memory_total_ -= static_cast<std::int64_t>(it->second.first.bytes.size() + it->second.first.material.size());
    order_.erase(it->second.second);
    memory_.erase(it);
  }
  order_.push_front(key);
  memory_.emplace(key, std::make_pair(std::move(entry), order_.begin()));
  memory_total_ += size;
  while (memory_total_ > memory_limit_ && !order_.empty()) {
    const auto victim = memory_.find(order_.back());
    memory_total_ -= static_cast<std::int64_t>(victim->second.first.bytes.size() + victim->second.first.material.size());
    memory_.erase(victim);
    order_.pop_back();
  }
}

void PgResultCache::forget_all() {
  std::lock_guard lock(mutex_);
  memory_.clear();
  order_.clear();
  memory_total_ = 0;
}

std::optional<std::string> PgResultCache::find(std::string_view kind, std::string_view key_material) {
  const std::string key = cache_key(kind, key_material);
  const std::int64_t now = pg_cache_now_ms();
  bool touch = false;
  {
    std::lock_guard lock(mutex_);
    if (auto it = memory_.find(key); it != memory_.end() && it->second.first.material == key_material) {
      order_.splice(order_.begin(), order_, it->second.second);
      ++hits_;
      ++memory_hits_;
      std::string bytes = it->second.first.bytes;
      if (now - it->second.first.touched_ms > kTouchEveryMs) {
        it->second.first.touched_ms = now;
        touch = true;
      }
      if (!touch) return bytes;
      try {
        // Under the lock only to keep the counters simple; the statement is one quick UPDATE.
        store_.pool().exec("UPDATE cache_entries SET last_used = $2::bigint, hits = hits + 1 WHERE key = $1",
                           {key, now});
      } catch (const std::exception&) {
      }
      return bytes;
    }
  }
  try {
    const PgResult rows = store_.pool().exec(
        "UPDATE cache_entries SET last_used = $2::bigint, hits = hits + 1 WHERE key = $1 RETURNING material, bytes, "
        "checksum",
        {key, now}, /*binary_result=*/true);
    std::lock_guard lock(mutex_);
    if (rows.rows() == 0 || rows.text(0, 0) != key_material) {
      ++misses_;
      return std::nullopt;
    }
    std::string bytes = rows.text(0, 1);
    // Damaged bytes (or an entry from before checksums) are a miss, recomputed and stored anew.
    if (rows.is_null(0, 2) || stored_checksum(bytes) != rows.text(0, 2)) {
      ++misses_;
      return std::nullopt;
    }
    remember(key, Cached{std::string(key_material), bytes, now});
    ++hits_;
    return bytes;
  } catch (const std::exception&) {
    std::lock_guard lock(mutex_);
    ++misses_;  // an unreachable cache is an empty one
    return std::nullopt;
  }
}

void PgResultCache::store(std::string_view kind, std::string_view key_material, std::string_view bytes) {
  const auto size = static_cast<std::int64_t>(bytes.size() + key_material.size());
  if (size > limit_bytes_) return;
  const std::string key = cache_key(kind, key_material);
  const std::int64_t now = pg_cache_now_ms();
  try {
    store_.pool().exec(
        "INSERT INTO cache_entries (key, kind, material, bytes, size, created_at, last_used, checksum) "
        "VALUES ($1, $2, $3, $4::bytea, $5::bigint, $6, $7::bigint, $8) "
        "ON CONFLICT (key) DO UPDATE SET kind = EXCLUDED.kind, material = EXCLUDED.material, bytes = EXCLUDED.bytes, "
        "size = EXCLUDED.size, created_at = EXCLUDED.created_at, last_used = EXCLUDED.last_used, "
        "checksum = EXCLUDED.checksum",
        {key, std::string(kind), std::string(key_material), PgParam::bytes(bytes), size, utc_now_rfc3339(), now,
         stored_checksum(bytes)});
    // The shared bound: keep the most recently used entries whose sizes add up to the limit,
    // delete the rest, whichever node stored them.
    const PgResult evicted = store_.pool().exec(
        "DELETE FROM cache_entries WHERE key IN (SELECT key FROM (SELECT key, SUM(size) OVER "
        "(ORDER BY last_used DESC, key) AS running FROM cache_entries) ranked WHERE running > $1::bigint)",
        {limit_bytes_});
    std::lock_guard lock(mutex_);
    remember(key, Cached{std::string(key_material), std::string(bytes), now});
    ++stores_;
    evictions_ += evicted.affected();
  } catch (const std::exception&) {
    // A cache that cannot write is only slower.
  }
}

ResultCacheStats PgResultCache::stats() const {
  const PgResult rows = store_.pool().exec("SELECT COUNT(*), COALESCE(SUM(size), 0) FROM cache_entries");
  ResultCacheStats s;
  s.entries = rows.int64(0, 0);
  s.bytes = rows.int64(0, 1);
  s.limit_bytes = limit_bytes_;
  std::lock_guard lock(mutex_);
  s.hits = hits_;
  s.misses = misses_;
  s.stores = stores_;
  s.evictions = evictions_;
  s.memory_bytes = memory_total_;
  return s;
}

std::vector<ResultCacheEntry> PgResultCache::entries(int limit) const {
  const PgResult rows = store_.pool().exec(
      "SELECT key, kind, size, hits, created_at, last_used FROM cache_entries ORDER BY last_used DESC, key LIMIT $1::int",
      {limit});
  std::vector<ResultCacheEntry> out;
  for (int r = 0; r < rows.rows(); ++r) {
    out.push_back({rows.text(r, 0), rows.text(r, 1), rows.int64(r, 2), rows.int64(r, 3), rows.text(r, 4),
                   rows.int64(r, 5)});
  }
  return out;
}

std::int64_t PgResultCache::clear() {
  const PgResult rows = store_.pool().exec(
      "WITH d AS (DELETE FROM cache_entries RETURNING 1) SELECT COUNT(*), pg_notify($1, 'x') FROM d",
      {store_.channel()});
  forget_all();
  return rows.int64(0, 0);
}

std::int64_t PgResultCache::memory_entries() const {
  std::lock_guard lock(mutex_);
  return static_cast<std::int64_t>(memory_.size());
}

std::int64_t PgResultCache::memory_bytes() const {
  std::lock_guard lock(mutex_);
  return memory_total_;
}

std::int64_t PgResultCache::memory_hits() const {
  std::lock_guard lock(mutex_);
  return memory_hits_;
}

}  // namespace aeroresp::server
