#pragma once
// api/openapi.yaml (embedded) as JSON for GET /v1/openapi.json: YAML is the source people edit,
// JSON what tools and tests load.

#include <nlohmann/json.hpp>

namespace aeroresp::server {

// Parsed once; throws std::runtime_error if the embedded document is missing or not YAML.
const nlohmann::json& openapi_document();

// YAML text to JSON: plain scalars become null, booleans, integers or numbers where YAML 1.2's
// core schema reads them so; quoted scalars stay strings.
nlohmann::json yaml_to_json(const std::string& yaml_text);

}  // namespace aeroresp::server
