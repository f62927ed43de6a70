#include "api/inputs/surface_catalog.hpp"
#include "api/inputs/embedded_json.hpp"

#include <map>
#include <mutex>
#include <set>
#include <stdexcept>

#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

constexpr std::string_view kSurfaceCatalogPrefix = "api/catalog/surfaces/";

// Read entry by entry as jobs name them (api/catalog/surfaces/<name>.json first); the list of
// names, or a name no file is called by, reads them all. Map nodes never move: pointers stay valid.
class SurfaceCatalogEntries {
 public:
  const nlohmann::json* find(std::string_view name) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = entries_.find(name); it != entries_.end()) return &it->second;
    if (!all_read_) {
      const std::string file = std::string(kSurfaceCatalogPrefix) + std::string(name) + ".json";
      if (resource(file)) {
        read(file);
        if (const auto it = entries_.find(name); it != entries_.end()) return &it->second;
      }
      read_all();
    }
    const auto it = entries_.find(name);
    return it == entries_.end() ? nullptr : &it->second;
  }

  std::vector<std::string> names() {
    const std::lock_guard<std::mutex> lock(mutex_);
    read_all();
    std::vector<std::string> out;
    for (const auto& [name, document] : entries_) out.push_back(name);
    return out;
  }

 private:
  void read(std::string_view resource_name) {
    if (read_.find(resource_name) != read_.end()) return;
    nlohmann::json document = read_embedded_json(*resource(resource_name));
    const std::string name = document.at("name").get<std::string>();
    if (!entries_.emplace(name, std::move(document)).second) {
      throw std::logic_error("surface catalog name '" + name + "' appears twice");
    }
    read_.emplace(resource_name);
  }
  void read_all() {
    if (all_read_) return;
    for (const std::string_view resource_name : resource_names(kSurfaceCatalogPrefix)) read(resource_name);
    all_read_ = true;
  }

  std::mutex mutex_;
  std::map<std::string, nlohmann::json, std::less<>> entries_;
  std::set<std::string, std::less<>> read_;  // resources parsed so far
  bool all_read_ = false;
};

SurfaceCatalogEntries& surface_entries() {
  static SurfaceCatalogEntries entries;
  return entries;
}

}  // namespace

std::vector<std::string> surface_catalog_names() { return surface_entries().names(); }

const nlohmann::json* surface_catalog_document(std::string_view name) { return surface_entries().find(name); }

}  // namespace aeroresp::api
