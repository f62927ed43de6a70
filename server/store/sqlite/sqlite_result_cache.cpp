#include "server/store/sqlite/sqlite_result_cache.hpp"

#include <chrono>
#include <exception>

#include "server/store/job_store.hpp"
#include "server/store/stored_checksum.hpp"

namespace aeroresp::server {
namespace {

std::int64_t sqlite_cache_now_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

SqliteResultCache::SqliteResultCache(const std::string& database_path, std::int64_t limit_bytes,
                                     std::int64_t memory_bytes)
    : CacheWithHeldEntries(limit_bytes, memory_bytes), db_(database_path) {
  db_.exec("PRAGMA synchronous=NORMAL");
  Statement total(db_, "SELECT COALESCE(SUM(size), 0) FROM cache_entries");
  total.step();
  total_bytes_ = total.column_int64(0);
  if (total_bytes_ > limit_bytes_) evict_to(limit_bytes_ > 0 ? limit_bytes_ : 0);
  db_.keep_prepared_statements();
}

std::optional<std::string> SqliteResultCache::find(std::string_view kind, std::string_view key_material) {
  HeldLookup found = find_held(kind, key_material, {});
  if (!found.hit) return std::nullopt;
  return std::move(found.bytes);
}

CacheStore::HeldLookup SqliteResultCache::find_held(std::string_view kind, std::string_view key_material,
                                                     std::string_view held) {
  const std::string key = cache_key(kind, key_material);
  const std::int64_t now = sqlite_cache_now_ms();
  HeldLookup found;
  const auto answer = [&](const std::string& bytes, std::string checksum) {
    found.hit = true;
    found.same = !held.empty() && held == checksum;
    if (!found.same) found.bytes = bytes;
    found.checksum = std::move(checksum);
    return found;
  };
  std::lock_guard lock(mutex_);
  if (HeldCacheEntry* in_memory = memory_.find(key, key_material)) {
    ++hits_;
    if (in_memory->tell_table_due(now)) {
      try {
        Statement touch(db_, "UPDATE cache_entries SET last_used = ?, hits = hits + 1 WHERE key = ?");
        touch.bind(1, now).bind(2, key).run();
      } catch (const std::exception&) {
        // The order of eviction is advisory; the bytes in memory are still right.
      }
    }
    return answer(in_memory->bytes, in_memory->checksum);
  }
  try {
    Statement query(db_, "SELECT material, bytes, checksum FROM cache_entries WHERE key = ?");
    query.bind(1, key);
    if (!query.step() || query.column_text(0) != key_material) {
      ++misses_;
      return found;
    }
    std::string bytes = query.column_blob(1);
    // Damaged bytes (or an entry from before checksums) are a miss: the job recomputes them
    // and stores them anew.
    std::string checksum = query.is_null(2) ? std::string() : query.column_text(2);
    const bool intact = !checksum.empty() && stored_checksum(bytes) == checksum;
    query.reset();
    if (!intact) {
      ++misses_;
      return found;
    }
    Statement touch(db_, "UPDATE cache_entries SET last_used = ?, hits = hits + 1 WHERE key = ?");
    touch.bind(1, now).bind(2, key).run();
    ++hits_;
    memory_.hold(key, HeldCacheEntry{std::string(key_material), bytes, checksum, now});
    return answer(bytes, std::move(checksum));
  } catch (const std::exception&) {
    ++misses_;  // an unreadable cache is an empty one
    return HeldLookup{};
  }
}

void SqliteResultCache::store(std::string_view kind, std::string_view key_material, std::string_view bytes) {
  const auto size = static_cast<std::int64_t>(bytes.size() + key_material.size());
  std::lock_guard lock(mutex_);
  if (size > limit_bytes_) return;
  const std::string key = cache_key(kind, key_material);
  memory_.remove(key);  // replaced: read back (and checked) anew
  try {
    Transaction transaction(db_);
    Statement old(db_, "SELECT size FROM cache_entries WHERE key = ?");
    old.bind(1, key);
    const std::int64_t replaced = old.step() ? old.column_int64(0) : 0;
    old.reset();
    Statement insert(db_,
                     "INSERT OR REPLACE INTO cache_entries (key, kind, material, bytes, size, created_at, last_used, "
                     "checksum) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, key).bind(2, kind).bind(3, key_material).bind_blob(4, bytes).bind(5, size);
    insert.bind(6, utc_now_rfc3339()).bind(7, sqlite_cache_now_ms()).bind(8, stored_checksum(bytes)).run();
    transaction.commit();
    total_bytes_ += size - replaced;
    ++stores_;
    if (total_bytes_ > limit_bytes_) evict_to(limit_bytes_);
  } catch (const std::exception&) {
    // See the header: a cache that cannot write is only slower.
  }
}

void SqliteResultCache::evict_to(std::int64_t target_bytes) {
  // Oldest first until the total fits; one transaction so a crash leaves the sum consistent.
  Transaction transaction(db_);
  Statement oldest(db_, "SELECT key, size FROM cache_entries ORDER BY last_used, key");
  std::vector<std::string> victims;
  std::int64_t total = total_bytes_;
  while (total > target_bytes && oldest.step()) {
    victims.push_back(oldest.column_text(0));
    total -= oldest.column_int64(1);
  }
  oldest.reset();
  Statement remove(db_, "DELETE FROM cache_entries WHERE key = ?");
  for (const std::string& key : victims) {
    remove.bind(1, key).run();
    remove.reset();
  }
  transaction.commit();
  for (const std::string& key : victims) memory_.remove(key);  // what the table no longer holds is not served
  total_bytes_ = total;
  evictions_ += static_cast<std::int64_t>(victims.size());
}

ResultCacheStats SqliteResultCache::stats() const {
  std::lock_guard lock(mutex_);
  Statement count(db_, "SELECT COUNT(*), COALESCE(SUM(size), 0) FROM cache_entries");
  count.step();
  ResultCacheStats s;
  s.entries = count.column_int64(0);
  s.bytes = count.column_int64(1);
  fill_process_stats(s);
  return s;
}

std::vector<ResultCacheEntry> SqliteResultCache::entries(int limit) const {
  std::lock_guard lock(mutex_);
  Statement query(db_,
                  "SELECT key, kind, size, hits, created_at, last_used FROM cache_entries "
                  "ORDER BY last_used DESC, key LIMIT ?");
  query.bind(1, limit);
  std::vector<ResultCacheEntry> out;
  while (query.step()) {
    out.push_back({query.column_text(0), query.column_text(1), query.column_int64(2), query.column_int64(3),
                   query.column_text(4), query.column_int64(5)});
  }
  return out;
}

std::int64_t SqliteResultCache::clear() {
  std::lock_guard lock(mutex_);
  Statement count(db_, "SELECT COUNT(*) FROM cache_entries");
  count.step();
  const std::int64_t n = count.column_int64(0);
  count.reset();
  db_.exec("DELETE FROM cache_entries");
  total_bytes_ = 0;
  memory_.clear();
  return n;
}

}  // namespace aeroresp::server
