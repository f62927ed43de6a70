#pragma once
// A ResultCache in memory, for tests of the api layer alone (the SQLite cache is tested in
// tests/server/): what a job stores it finds again, within the test's lifetime.

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "api/jobs/job_context.hpp"

namespace aeroresp::testing {

class MemoryResultCache : public api::ResultCache {
 public:
  std::optional<std::string> find(std::string_view kind, std::string_view key) override {
    const auto it = entries_.find(entry_key(kind, key));
    if (it == entries_.end()) return std::nullopt;
    return it->second;
  }
  void store(std::string_view kind, std::string_view key, std::string_view bytes) override {
    entries_[entry_key(kind, key)] = std::string(bytes);
  }
  std::size_t size() const { return entries_.size(); }

 private:
  static std::string entry_key(std::string_view kind, std::string_view key) {
    return std::string(kind) + '\n' + std::string(key);
  }
  std::map<std::string, std::string> entries_;
};

}  // namespace aeroresp::testing
