#pragma once
// A catalog of embedded documents (api/catalog/<folder>/<name>.json), read entry by entry as
// jobs name them: a job that names one entry parses that one (the file called by its name
// first); the list of names, or a name no file is called by, reads them all. Map nodes never
// move, so the entries handed out stay valid. One for the vehicles, the winds and the surfaces.

#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "api/resources.hpp"

namespace aeroresp::api {

// `Mutex` is std::recursive_mutex where reading an entry may look up another of the same
// catalog (a wind built on another catalog wind).
template <typename Entry, typename Mutex = std::mutex>
class LazyCatalog {
 public:
  // Reads one resource into its entry and the name it is listed under.
  using Reader = std::function<std::pair<std::string, Entry>(std::string_view resource_name)>;

  LazyCatalog(std::string_view prefix, Reader reader) : prefix_(prefix), reader_(std::move(reader)) {}

  // The entry called `name`, or nullptr.
  const Entry* find(std::string_view name) {
    const std::lock_guard<Mutex> lock(mutex_);
    if (const auto it = entries_.find(name); it != entries_.end()) return &it->second;
    if (!all_read_) {
      const std::string file = std::string(prefix_) + std::string(name) + ".json";
      if (resource(file)) {
        read(file);
        if (const auto it = entries_.find(name); it != entries_.end()) return &it->second;
      }
      read_all();
    }
    const auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }

  // Every entry's name, in order.
  std::vector<std::string> names() {
    const std::lock_guard<Mutex> lock(mutex_);
    read_all();
    std::vector<std::string> out;
    for (const auto& entry : entries_) out.push_back(entry.first);
    return out;
  }

 private:
  void read(std::string_view resource_name) {
    if (read_.find(resource_name) != read_.end()) return;
    auto [name, entry] = reader_(resource_name);
    if (entries_.find(name) != entries_.end()) {
      throw std::logic_error("catalog name '" + name + "' appears twice under " + std::string(prefix_));
    }
    entries_.emplace(std::move(name), std::move(entry));
    read_.emplace(resource_name);
  }
  void read_all() {
    if (all_read_) return;
    for (const std::string_view resource_name : resource_names(prefix_)) read(resource_name);
    all_read_ = true;
  }

  std::string_view prefix_;
  Reader reader_;
  Mutex mutex_;
  std::map<std::string, Entry, std::less<>> entries_;
  std::set<std::string, std::less<>> read_;  // resources parsed so far
  bool all_read_ = false;
};

}  // namespace aeroresp::api
