// The entries a cache holds in memory in front of its table (HeldCacheEntries), alone: the
// least recently used leave first, the byte bound is never passed, an entry larger than the
// bound is not held, a replaced or removed entry is gone, and bytes() is the exact sum.

#include "server/store/held_cache_entries.hpp"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

namespace aeroresp::server {
namespace {

HeldCacheEntry held_entry(const std::string& material, std::size_t bytes, char fill = 'x') {
  return HeldCacheEntry{material, std::string(bytes, fill), "sum-" + material, 0};
}

TEST(HeldCacheEntries, TheLeastRecentlyUsedLeaveFirst) {
  HeldCacheEntries held(300);  // three entries of 100 (99 bytes and a 1-byte material)
  held.hold("a", held_entry("a", 99));
  held.hold("b", held_entry("b", 99));
  held.hold("c", held_entry("c", 99));
  ASSERT_NE(held.find("a", "a"), nullptr);  // a is now the most recent: b is the least
  held.hold("d", held_entry("d", 99));            // 400 > 300: b leaves; d, a, c remain
  EXPECT_EQ(held.find("b", "b"), nullptr);
  ASSERT_NE(held.find("c", "c"), nullptr);
  ASSERT_NE(held.find("d", "d"), nullptr);  // most recent first: d, c, a
  held.hold("e", held_entry("e", 99));            // a leaves
  EXPECT_EQ(held.find("a", "a"), nullptr);
  EXPECT_NE(held.find("c", "c"), nullptr);
  EXPECT_NE(held.find("d", "d"), nullptr);
  EXPECT_NE(held.find("e", "e"), nullptr);
  EXPECT_EQ(held.entries(), 3);
  EXPECT_EQ(held.bytes(), 300);
}

TEST(HeldCacheEntries, TheByteBoundIsNeverPassed) {
  const std::int64_t bound = 1000;
  HeldCacheEntries held(bound);
  std::int64_t largest = 0;
  for (int i = 0; i < 200; ++i) {
    const std::string material = "m" + std::to_string(i);
    held.hold(material, held_entry(material, static_cast<std::size_t>((i * 37) % 400)));
    EXPECT_LE(held.bytes(), bound) << "after entry " << i;
    largest = std::max(largest, held.bytes());
  }
  EXPECT_GT(largest, bound / 2);  // it does fill up, not hold one entry at a time
}

TEST(HeldCacheEntries, AnEntryLargerThanTheBoundIsNotHeld) {
  HeldCacheEntries held(100);
  held.hold("small", held_entry("small", 20));
  held.hold("big", held_entry("big", 98));  // 98 + 3 = 101 > 100
  EXPECT_EQ(held.find("big", "big"), nullptr);
  EXPECT_NE(held.find("small", "small"), nullptr);  // and nothing else was sent out for it
  EXPECT_EQ(held.bytes(), 25);
  held.hold("exact", held_entry("exact", 95));  // 100: fits alone, so the other leaves
  EXPECT_NE(held.find("exact", "exact"), nullptr);
  EXPECT_EQ(held.find("small", "small"), nullptr);
  EXPECT_EQ(held.bytes(), 100);

  HeldCacheEntries none(0);
  none.hold("a", held_entry("a", 1));
  EXPECT_EQ(none.entries(), 0);
  EXPECT_EQ(none.bytes(), 0);
}

TEST(HeldCacheEntries, ReplacingOrRemovingAnEntryTakesItOut) {
  HeldCacheEntries held(100);
  held.hold("k", held_entry("m", 40, 'x'));
  held.hold("k", held_entry("m", 10, 'y'));  // replaced: the new bytes, the old ones' size gone
  ASSERT_NE(held.find("k", "m"), nullptr);
  EXPECT_EQ(held.find("k", "m")->bytes, std::string(10, 'y'));
  EXPECT_EQ(held.entries(), 1);
  EXPECT_EQ(held.bytes(), 11);
  held.hold("k", held_entry("m", 200));  // a replacement too large to hold: the old one leaves anyway
  EXPECT_EQ(held.find("k", "m"), nullptr);
  EXPECT_EQ(held.bytes(), 0);

  held.hold("k", held_entry("m", 10));
  held.hold("j", held_entry("n", 10));
  held.remove("k");
  held.remove("absent");
  EXPECT_EQ(held.find("k", "m"), nullptr);
  EXPECT_NE(held.find("j", "n"), nullptr);
  EXPECT_EQ(held.bytes(), 11);
  held.clear();
  EXPECT_EQ(held.entries(), 0);
  EXPECT_EQ(held.bytes(), 0);
  EXPECT_EQ(held.find("j", "n"), nullptr);
}

TEST(HeldCacheEntries, OtherMaterialUnderTheSameKeyIsNotFound) {
  HeldCacheEntries held(100);
  held.hold("k", held_entry("m", 10));
  EXPECT_EQ(held.find("k", "other"), nullptr);
  EXPECT_EQ(held.hits(), 0);
  const HeldCacheEntry* found = held.find("k", "m");
  ASSERT_NE(found, nullptr);
  EXPECT_EQ(found->checksum, "sum-m");
  EXPECT_EQ(held.hits(), 1);
}

TEST(HeldCacheEntries, BytesAreTheExactSumOfBytesAndMaterial) {
  HeldCacheEntries held(1 << 20);
  std::int64_t expected = 0;
  for (int i = 0; i < 10; ++i) {
    HeldCacheEntry e = held_entry(std::string(static_cast<std::size_t>(i + 1), 'm'), static_cast<std::size_t>(7 * i));
    expected += HeldCacheEntries::size_of(e);
    EXPECT_EQ(HeldCacheEntries::size_of(e), static_cast<std::int64_t>(e.bytes.size() + e.material.size()));
    held.hold("k" + std::to_string(i), std::move(e));
    EXPECT_EQ(held.bytes(), expected);
  }
  held.remove("k3");
  expected -= 4 + 21;
  EXPECT_EQ(held.bytes(), expected);
  EXPECT_EQ(held.entries(), 9);
}

TEST(HeldCacheEntries, TheBackendsBoundAndTheTableTold) {
  EXPECT_EQ(HeldCacheEntries::bound_for(-1, 256ll << 20), 64ll << 20);  // the smaller of the limit and 64 MiB
  EXPECT_EQ(HeldCacheEntries::bound_for(-1, 1000), 1000);
  EXPECT_EQ(HeldCacheEntries::bound_for(0, 1000), 0);  // asked: as given
  EXPECT_EQ(HeldCacheEntries::bound_for(5000, 1000), 5000);

  HeldCacheEntry e = held_entry("m", 1);
  e.touched_ms = 1000;
  EXPECT_FALSE(e.tell_table_due(1000 + HeldCacheEntry::kTellTableEveryMs));
  EXPECT_EQ(e.touched_ms, 1000);
  EXPECT_TRUE(e.tell_table_due(1001 + HeldCacheEntry::kTellTableEveryMs));
  EXPECT_EQ(e.touched_ms, 1001 + HeldCacheEntry::kTellTableEveryMs);
}

}  // namespace
}  // namespace aeroresp::server
