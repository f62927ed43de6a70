#include "server/store/postgresql/pg_result_cache.hpp"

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

}  // namespace

PgResultCache::PgResultCache(PgJobStore& store, std::int64_t limit_bytes, std::int64_t memory_bytes)
    : CacheWithHeldEntries(limit_bytes, memory_bytes), store_(store) {
  subscription_ = store_.subscribe([this](const StoreEvent& event) {
    if (event.type == StoreEvent::Type::cache_cleared) forget_all();
  });
}

PgResultCache::~PgResultCache() { store_.unsubscribe(subscription_); }

void PgResultCache::forget_all() {
  std::lock_guard lock(mutex_);
  memory_.clear();
}

std::optional<std::string> PgResultCache::find(std::string_view kind, std::string_view key_material) {
  const std::string key = cache_key(kind, key_material);
  const std::int64_t now = pg_cache_now_ms();
  {
    std::lock_guard lock(mutex_);
    if (HeldCacheEntry* in_memory = memory_.find(key, key_material)) {
      ++hits_;
      std::string bytes = in_memory->bytes;
      if (!in_memory->tell_table_due(now)) return bytes;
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
    memory_.hold(key, HeldCacheEntry{std::string(key_material), bytes, {}, now});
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
    memory_.hold(key, HeldCacheEntry{std::string(key_material), std::string(bytes), {}, now});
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
  std::lock_guard lock(mutex_);
  fill_process_stats(s);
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

}  // namespace aeroresp::server
