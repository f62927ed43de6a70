#include "api/inputs/surface_catalog.hpp"
#include "api/inputs/embedded_json.hpp"

#include <string>
#include <utility>

#include "api/inputs/lazy_catalog.hpp"
#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

constexpr std::string_view kSurfaceCatalogPrefix = "api/catalog/surfaces/";

std::pair<std::string, nlohmann::json> read_catalog_surface(std::string_view resource_name) {
  nlohmann::json document = read_embedded_json(*resource(resource_name));
  std::string name = document.at("name").get<std::string>();
  return {std::move(name), std::move(document)};
}

LazyCatalog<nlohmann::json>& surface_entries() {
  static LazyCatalog<nlohmann::json> entries(kSurfaceCatalogPrefix, &read_catalog_surface);
  return entries;
}

}  // namespace

std::vector<std::string> surface_catalog_names() { return surface_entries().names(); }

const nlohmann::json* surface_catalog_document(std::string_view name) { return surface_entries().find(name); }

}  // namespace aeroresp::api
