#pragma once
// Built-in catalog of lifting surfaces (api/catalog/surfaces/*.json, embedded): the MIT/WADC
// swept all-moving stabilizers SWS-* of the seed's App. II Tables 1-4, each with its model
// (the "surface" block, in the flutter job's swept_surface format) and what was measured
// (frequencies, damping, pitch data and the Table 4 flutter point with its tunnel
// conditions). Values and their sources: docs/catalog/sws-stabilizers.md.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

// Catalog names in order ("sws-1-98", "sws-3d-87", ...), parsed once.
std::vector<std::string> surface_catalog_names();

// The whole catalog document of `name`, or nullptr if there is none.
const nlohmann::json* surface_catalog_document(std::string_view name);

}  // namespace aeroresp::api
