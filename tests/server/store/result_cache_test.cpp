// The SQLite result cache on a real database file: content addressing (the material, not only
// its hash, must match), least-recently-used eviction under the size limit, persistence.

#include "server/store/sqlite/sqlite_result_cache.hpp"

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "server/store/sqlite/sqlite_job_store.hpp"
#include "server/store/sqlite/sqlite_database.hpp"

namespace aeroresp::server {
namespace {

class ResultCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device device;
    dir_ = std::filesystem::temp_directory_path() /
           ("aeroresp-cache-test-" + std::to_string(::getpid()) + "-" + std::to_string(device()));
    std::filesystem::create_directories(dir_);
    SqliteJobStore store(path());  // creates the cache table (migration 2)
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::string path() const { return (dir_ / "jobs.db").string(); }
  std::filesystem::path dir_;
};

TEST_F(ResultCacheTest, FindsWhatWasStoredByItsMaterial) {
  SqliteResultCache cache(path(), 1 << 20);
  EXPECT_FALSE(cache.find("kernel", R"({"band":70})"));
  cache.store("kernel", R"({"band":70})", std::string("\x01\x00\x02", 3));
  const auto bytes = cache.find("kernel", R"({"band":70})");
  ASSERT_TRUE(bytes);
  EXPECT_EQ(*bytes, std::string("\x01\x00\x02", 3));  // binary-safe
  EXPECT_FALSE(cache.find("kernel", R"({"band":80})"));
  EXPECT_FALSE(cache.find("series", R"({"band":70})"));  // the kind is part of the key
  const ResultCacheStats s = cache.stats();
  EXPECT_EQ(s.entries, 1);
  EXPECT_EQ(s.hits, 1);
  EXPECT_EQ(s.misses, 3);
}

TEST_F(ResultCacheTest, SameHashWithOtherMaterialIsAMiss) {
  SqliteResultCache cache(path(), 1 << 20);
  // Plant an entry under the key of material A but holding material B: a hash collision.
  {
    Database db(path());
    Statement insert(db,
                     "INSERT INTO cache_entries (key, kind, material, bytes, size, created_at, last_used) "
                     "VALUES (?, 'kernel', 'B', x'07', 2, 'now', 1)");
    insert.bind(1, cache_key("kernel", "A")).run();
  }
  EXPECT_FALSE(cache.find("kernel", "A"));
}

TEST_F(ResultCacheTest, EvictsLeastRecentlyUsedFirst) {
  // Each entry costs its bytes plus its material: 100 + 1.
  SqliteResultCache cache(path(), 350);
  const std::string hundred(100, 'x');
  // last_used has millisecond resolution: space the uses out.
  cache.store("k", "a", hundred);
  ::usleep(2000);
  cache.store("k", "b", hundred);
  ::usleep(2000);
  cache.store("k", "c", hundred);
  ::usleep(2000);
  ASSERT_TRUE(cache.find("k", "a"));  // a is now the most recent
  ::usleep(2000);
  cache.store("k", "d", hundred);  // 404 > 350: the oldest (b) goes
  EXPECT_TRUE(cache.find("k", "a"));
  EXPECT_FALSE(cache.find("k", "b"));
  EXPECT_TRUE(cache.find("k", "c"));
  EXPECT_TRUE(cache.find("k", "d"));
  const ResultCacheStats s = cache.stats();
  EXPECT_EQ(s.entries, 3);
  EXPECT_EQ(s.bytes, 303);
  EXPECT_EQ(s.evictions, 1);
  EXPECT_LE(s.bytes, s.limit_bytes);
}

TEST_F(ResultCacheTest, EntryLargerThanTheLimitIsNotStored) {
  SqliteResultCache cache(path(), 50);
  cache.store("k", "big", std::string(100, 'x'));
  EXPECT_FALSE(cache.find("k", "big"));
  EXPECT_EQ(cache.stats().entries, 0);
}

TEST_F(ResultCacheTest, ReplacingAnEntryKeepsTheSizeRight) {
  SqliteResultCache cache(path(), 1000);
  cache.store("k", "a", std::string(100, 'x'));
  cache.store("k", "a", std::string(10, 'y'));
  EXPECT_EQ(*cache.find("k", "a"), std::string(10, 'y'));
  EXPECT_EQ(cache.stats().bytes, 11);
  EXPECT_EQ(cache.stats().entries, 1);
}

TEST_F(ResultCacheTest, PersistsAcrossReopenAndClears) {
  {
    SqliteResultCache cache(path(), 1000);
    cache.store("k", "a", "bytes");
  }
  SqliteResultCache cache(path(), 1000);
  EXPECT_EQ(cache.stats().bytes, 6);
  EXPECT_EQ(*cache.find("k", "a"), "bytes");
  EXPECT_EQ(cache.entries().size(), 1u);
  EXPECT_EQ(cache.entries()[0].hits, 1);
  EXPECT_EQ(cache.clear(), 1);
  EXPECT_FALSE(cache.find("k", "a"));
  EXPECT_EQ(cache.stats().bytes, 0);
}

TEST_F(ResultCacheTest, ASmallerLimitAtOpenEvicts) {
  {
    SqliteResultCache cache(path(), 1000);
    for (const char* m : {"a", "b", "c"}) cache.store("k", m, std::string(99, 'x'));
  }
  SqliteResultCache cache(path(), 250);
  EXPECT_LE(cache.stats().bytes, 250);
  EXPECT_EQ(cache.stats().entries, 2);
}

TEST(CacheKey, DependsOnKindAndEveryByteOfTheMaterial) {
  EXPECT_EQ(cache_key("k", "abc"), cache_key("k", "abc"));
  EXPECT_NE(cache_key("k", "abc"), cache_key("k", "abd"));
  EXPECT_NE(cache_key("k", "abc"), cache_key("j", "abc"));
  EXPECT_EQ(cache_key("k", "").size(), 2u + 16u);
}

// The memory in front of the table: entries read back are kept within its bound, most recently
// used first, and a hit from it returns the same bytes without reading the table.
TEST_F(ResultCacheTest, EntriesReadBackAreKeptInMemoryWithinItsBound) {
  SqliteResultCache cache(path(), 1 << 20, 250);  // 250 bytes of memory: two entries of 101
  const std::string hundred(100, 'x');
  for (const char* m : {"a", "b", "c"}) cache.store("k", m, hundred);
  EXPECT_EQ(cache.memory_entries(), 0);  // only stored: the first hit reads it back and checks it
  ASSERT_TRUE(cache.find("k", "a"));
  ASSERT_TRUE(cache.find("k", "b"));
  EXPECT_EQ(cache.memory_entries(), 2);
  EXPECT_EQ(cache.memory_bytes(), 202);
  EXPECT_EQ(cache.memory_hits(), 0);
  ASSERT_TRUE(cache.find("k", "a"));  // from memory; a is now the most recent
  EXPECT_EQ(cache.memory_hits(), 1);
  ASSERT_TRUE(cache.find("k", "c"));  // read back: the least recent (b) leaves the memory
  EXPECT_EQ(cache.memory_entries(), 2);
  EXPECT_LE(cache.memory_bytes(), 250);
  EXPECT_EQ(*cache.find("k", "a"), hundred);
  EXPECT_EQ(cache.memory_hits(), 2);
  EXPECT_EQ(*cache.find("k", "b"), hundred);  // from the table again
  EXPECT_EQ(cache.memory_hits(), 2);
  EXPECT_EQ(cache.stats().hits, 6);
}

TEST_F(ResultCacheTest, AnEntryEvictedReplacedOrClearedIsNotServedFromMemory) {
  SqliteResultCache cache(path(), 350);
  const std::string hundred(100, 'x');
  cache.store("k", "a", hundred);
  ASSERT_TRUE(cache.find("k", "a"));  // remembered
  EXPECT_EQ(cache.memory_entries(), 1);
  ::usleep(2000);
  cache.store("k", "b", hundred);
  ::usleep(2000);
  cache.store("k", "c", hundred);
  ::usleep(2000);
  cache.store("k", "d", hundred);  // 404 > 350: the oldest in the table (a) goes, from memory too
  EXPECT_FALSE(cache.find("k", "a"));
  EXPECT_EQ(cache.memory_entries(), 0);
  EXPECT_EQ(cache.stats().evictions, 1);

  ASSERT_TRUE(cache.find("k", "b"));
  cache.store("k", "b", std::string(10, 'y'));  // replaced: the new bytes, read back anew
  EXPECT_EQ(*cache.find("k", "b"), std::string(10, 'y'));
  EXPECT_EQ(cache.clear(), 3);
  EXPECT_EQ(cache.memory_entries(), 0);
  EXPECT_EQ(cache.memory_bytes(), 0);
  EXPECT_FALSE(cache.find("k", "b"));
}

TEST_F(ResultCacheTest, NoMemoryWithoutRoomForAnEntry) {
  SqliteResultCache cache(path(), 1 << 20, 0);
  cache.store("k", "a", "bytes");
  EXPECT_EQ(*cache.find("k", "a"), "bytes");
  EXPECT_EQ(*cache.find("k", "a"), "bytes");
  EXPECT_EQ(cache.memory_entries(), 0);
  EXPECT_EQ(cache.memory_hits(), 0);
}

}  // namespace
}  // namespace aeroresp::server
