#pragma once
// JSON Schema (draft-07) validation of job documents against the schemas embedded in the binary.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

// Validates `document` against the embedded schema `schema_resource` (a resource name such as
// "schemas/growth_functions.job.schema.json"). A `$ref` to another file ("vehicle.schema.json",
// or any URI ending in that name) resolves to the embedded "schemas/<file>".
// Parsed schemas are cached; safe to call from several threads.
// Throws ProblemError 422 "schema-violation" at the field that is wrong, saying what was expected
// (the type by name, the allowed values, the nearest known name for a misspelt property); for a
// oneOf/anyOf only the branch the document evidently meant (from its keys) is reported; one
// finding per field. Throws ProblemError 500 "internal" when the schema itself is missing or unusable.
void validate_against_schema(const nlohmann::json& document, std::string_view schema_resource);

// The candidate a misspelt `name` most likely meant (a few edits away, case-blind, or the same name
// with or without a unit suffix), or nullopt when none is near.
std::optional<std::string> nearest_name(std::string_view name, const std::vector<std::string>& candidates);

// RFC 6901 pointer for a valijson error context such as {"<root>", "[aero]", "[1]"} -> "/aero/1".
std::string json_pointer_from_validation_context(const std::vector<std::string>& context);

}  // namespace aeroresp::api
