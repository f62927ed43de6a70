#include "api/surface_catalog.hpp"

#include <map>
#include <stdexcept>

#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

constexpr std::string_view kSurfaceCatalogPrefix = "api/catalog/surfaces/";

const std::map<std::string, nlohmann::json, std::less<>>& surface_entries() {
  static const auto entries = [] {
    std::map<std::string, nlohmann::json, std::less<>> out;
    for (const std::string_view resource_name : resource_names(kSurfaceCatalogPrefix)) {
      nlohmann::json document = nlohmann::json::parse(*resource(resource_name));
      const std::string name = document.at("name").get<std::string>();
      if (!out.emplace(name, std::move(document)).second) {
        throw std::logic_error("surface catalog name '" + name + "' appears twice");
      }
    }
    return out;
  }();
  return entries;
}

}  // namespace

std::vector<std::string> surface_catalog_names() {
  std::vector<std::string> names;
  for (const auto& [name, document] : surface_entries()) names.push_back(name);
  return names;
}

const nlohmann::json* surface_catalog_document(std::string_view name) {
  const auto it = surface_entries().find(name);
  return it == surface_entries().end() ? nullptr : &it->second;
}

}  // namespace aeroresp::api
