#include "server/store/held_cache_entries.hpp"

#include <algorithm>

namespace aeroresp::server {

bool HeldCacheEntry::tell_table_due(std::int64_t now_ms) {
  if (now_ms - touched_ms <= kTellTableEveryMs) return false;
  touched_ms = now_ms;
  return true;
}

std::int64_t HeldCacheEntries::bound_for(std::int64_t asked_bytes, std::int64_t cache_limit_bytes) {
  return asked_bytes >= 0 ? asked_bytes : std::min<std::int64_t>(cache_limit_bytes, 64ll << 20);
}

std::int64_t HeldCacheEntries::size_of(const HeldCacheEntry& entry) {
  return static_cast<std::int64_t>(entry.bytes.size() + entry.material.size());
}

HeldCacheEntry* HeldCacheEntries::find(const std::string& key, std::string_view material) {
  const auto it = held_.find(key);
  if (it == held_.end() || it->second.first.material != material) return nullptr;
  order_.splice(order_.begin(), order_, it->second.second);
  ++hits_;
  return &it->second.first;
}

void HeldCacheEntries::remove(const std::string& key) {
  const auto it = held_.find(key);
  if (it == held_.end()) return;
  total_ -= size_of(it->second.first);
  order_.erase(it->second.second);
  held_.erase(it);
}

void HeldCacheEntries::hold(const std::string& key, HeldCacheEntry entry) {
  remove(key);
  const std::int64_t size = size_of(entry);
  if (size > bound_) return;
  order_.push_front(key);
  held_.emplace(key, std::make_pair(std::move(entry), order_.begin()));
  total_ += size;
  while (total_ > bound_ && !order_.empty()) remove(order_.back());
}

void HeldCacheEntries::clear() {
  held_.clear();
  order_.clear();
  total_ = 0;
}

}  // namespace aeroresp::server
