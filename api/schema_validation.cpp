// GCC 12 reports a false -Wrestrict inside libstdc++'s string code as inlined into valijson's
// JSON-pointer helpers (GCC bug 105329). The warning is attributed to char_traits.h, so it can only
// be silenced before the first standard header is read; it is off for this file only.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "api/schema_validation.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "api/problem.hpp"
#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

constexpr std::string_view kSchemaDirectory = "schemas/";

[[noreturn]] void throw_internal(std::string detail) {
  throw_problem(500, "internal", "Internal error", std::move(detail));
}

nlohmann::json parse_embedded_json(std::string_view resource_name) {
  const std::optional<std::string_view> text = resource(resource_name);
  if (!text) throw_internal("embedded schema '" + std::string(resource_name) + "' does not exist");
  try {
    return nlohmann::json::parse(text->begin(), text->end());
  } catch (const nlohmann::json::exception& e) {
    throw_internal("embedded schema '" + std::string(resource_name) + "' is not JSON: " + e.what());
  }
}

// A `$ref` names a schema file; whatever base URI it was resolved against, only the last path
// segment matters because every schema lives flat in schemas/.
std::string resource_for_reference(const std::string& uri) {
  std::string name = uri.substr(0, uri.find('#'));
  const std::size_t slash = name.find_last_of('/');
  if (slash != std::string::npos) name.erase(0, slash + 1);
  return std::string(kSchemaDirectory) + name;
}

std::unique_ptr<valijson::Schema> load_schema(std::string_view resource_name) {
  const nlohmann::json document = parse_embedded_json(resource_name);
  auto schema = std::make_unique<valijson::Schema>();
  const auto fetch = [](const std::string& uri) -> const nlohmann::json* {
    const std::string referenced = resource_for_reference(uri);
    const std::optional<std::string_view> text = resource(referenced);
    if (!text) return nullptr;  // valijson reports the failed fetch with the URI
    return new nlohmann::json(nlohmann::json::parse(text->begin(), text->end()));
  };
  const auto release = [](const nlohmann::json* fetched) { delete fetched; };
  try {
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    parser.populateSchema(valijson::adapters::NlohmannJsonAdapter(document), *schema, fetch,
                          release);
  } catch (const std::exception& e) {
    throw_internal("embedded schema '" + std::string(resource_name) + "' cannot be used: " +
                   e.what());
  }
  return schema;
}

// Parsed schemas live for the whole process; std::map nodes never move, so references handed
// out stay valid after the lock is released. A valijson::Schema is only read during validation.
class SchemaCache {
 public:
  const valijson::Schema& get(std::string_view resource_name) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = schemas_.find(resource_name);
    if (found != schemas_.end()) return *found->second;
    auto inserted = schemas_.emplace(std::string(resource_name), load_schema(resource_name));
    return *inserted.first->second;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::unique_ptr<valijson::Schema>, std::less<>> schemas_;
};

SchemaCache& schema_cache() {
  static SchemaCache cache;
  return cache;
}

// The property valijson names in a message it reports against the enclosing object, e.g.
// "Missing required property 'kind'." (these message shapes are those of valijson 1.0).
std::optional<std::string> property_named_in(const std::string& description) {
  constexpr std::string_view kMissing = "Missing required property '";
  constexpr std::string_view kUnexpected = "Object contains a property ";
  constexpr std::string_view kUnexpectedName = "constraints: '";
  constexpr std::string_view kEnd = "'.";
  std::size_t begin = std::string::npos;
  if (description.compare(0, kMissing.size(), kMissing) == 0) {
    begin = kMissing.size();
  } else if (description.compare(0, kUnexpected.size(), kUnexpected) == 0) {
    const std::size_t at = description.find(kUnexpectedName);
    if (at != std::string::npos) begin = at + kUnexpectedName.size();
  }
  if (begin == std::string::npos || description.size() < begin + kEnd.size() ||
      description.compare(description.size() - kEnd.size(), kEnd.size(), kEnd) != 0) {
    return std::nullopt;
  }
  return description.substr(begin, description.size() - kEnd.size() - begin);
}

struct Violation {
  std::string pointer;
  std::string description;
  std::size_t depth = 0;  // reference tokens in the pointer
};

// A missing or unexpected property is reported by valijson against the enclosing object; point
// at the property itself, which is the field the client has to add or remove.
Violation to_violation(const valijson::ValidationResults::Error& error) {
  Violation v{json_pointer_from_validation_context(error.context), error.description, 0};
  v.depth = error.context.empty() ? 0 : error.context.size() - 1;
  if (const std::optional<std::string> name = property_named_in(error.description)) {
    v.pointer = append_json_pointer(v.pointer, *name);
    ++v.depth;
  }
  return v;
}

std::string describe_field(const nlohmann::json& document, const std::string& pointer) {
  if (pointer.empty()) return "the document";
  std::string text = "field '" + pointer + "'";
  try {
    const nlohmann::json::json_pointer location(pointer);
    if (document.contains(location)) {
      std::string value = document.at(location).dump();
      constexpr std::size_t kMaxShown = 60;
      if (value.size() > kMaxShown) value = value.substr(0, kMaxShown) + "...";
      text += " (value " + value + ")";
    }
  } catch (const nlohmann::json::exception&) {
    // A pointer nlohmann cannot parse still names the field; just leave the value out.
  }
  return text;
}

bool is_proper_prefix(const std::string& ancestor, const std::string& pointer) {
  return pointer.size() > ancestor.size() && pointer.compare(0, ancestor.size(), ancestor) == 0 &&
         pointer[ancestor.size()] == '/';
}

// The fields, besides `primary`, that break a rule themselves: an error whose field encloses
// another reported field is only valijson's summary of that deeper failure.
std::vector<std::string> other_offending_fields(const std::vector<Violation>& violations,
                                                const std::string& primary) {
  std::vector<std::string> fields;
  for (const Violation& v : violations) {
    if (v.pointer == primary || is_proper_prefix(v.pointer, primary)) continue;
    const bool summary = std::any_of(violations.begin(), violations.end(), [&](const Violation& w) {
      return is_proper_prefix(v.pointer, w.pointer);
    });
    if (summary) continue;
    if (std::find(fields.begin(), fields.end(), v.pointer) == fields.end()) {
      fields.push_back(v.pointer);
    }
  }
  return fields;
}

// valijson's nlohmann adapter reads every integer as int64_t: an unsigned above INT64_MAX
// (2^64 - 1) wraps negative and passes "maximum". The document it validates has such
// numbers saturated to INT64_MAX, which keeps their order against every bound a schema can
// state in the int64 range and keeps them integers; the problem still shows the real value.
bool has_huge_unsigned(const nlohmann::json& value) {
  if (value.is_number_unsigned()) {
    return value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  }
  if (value.is_structured()) {
    for (const auto& element : value) {
      if (has_huge_unsigned(element)) return true;
    }
  }
  return false;
}

void saturate_huge_unsigned(nlohmann::json& value) {
  if (value.is_number_unsigned()) {
    if (value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      value = std::numeric_limits<std::int64_t>::max();
    }
  } else if (value.is_structured()) {
    for (auto& element : value) saturate_huge_unsigned(element);
  }
}

}  // namespace

std::string json_pointer_from_validation_context(const std::vector<std::string>& context) {
  std::string pointer;
  for (const std::string& element : context) {
    if (element == "<root>") continue;
    std::string_view token = element;
    // valijson writes both property names and array indices as "[token]".
    if (token.size() >= 2 && token.front() == '[' && token.back() == ']') {
      token = token.substr(1, token.size() - 2);
    }
    pointer = append_json_pointer(pointer, token);
  }
  return pointer;
}

void validate_against_schema(const nlohmann::json& document, std::string_view schema_resource) {
  const valijson::Schema& schema = schema_cache().get(schema_resource);
  valijson::Validator validator;  // per call: it owns a regex cache and is not thread-safe
  valijson::ValidationResults results;
  std::optional<nlohmann::json> saturated;
  if (has_huge_unsigned(document)) saturate_huge_unsigned(saturated.emplace(document));
  if (validator.validate(schema, valijson::adapters::NlohmannJsonAdapter(saturated ? *saturated : document),
                         &results)) {
    return;
  }

  std::vector<Violation> violations;
  for (const valijson::ValidationResults::Error& error : results) {
    violations.push_back(to_violation(error));
  }
  if (violations.empty()) violations.push_back({"", "the document does not match the schema", 0});

  // valijson reports a failure at every level it unwinds through ("Failed to validate item #1
  // in array." above the enum failure of that item); the deepest one is the actual rule broken.
  // Ties keep the first reported.
  std::size_t chosen = 0;
  for (std::size_t i = 1; i < violations.size(); ++i) {
    if (violations[i].depth > violations[chosen].depth) chosen = i;
  }
  const Violation& primary = violations[chosen];

  std::string detail = describe_field(document, primary.pointer) + ": " + primary.description;
  const std::vector<std::string> others = other_offending_fields(violations, primary.pointer);
  if (!others.empty()) {
    detail += " Other fields in violation:";
    for (std::size_t i = 0; i < others.size(); ++i) {
      detail += (i == 0 ? " '" : ", '") + others[i] + "'";
    }
    detail += ".";
  }
  throw_problem(422, "schema-violation", "Job does not match its schema", std::move(detail),
                primary.pointer);
}

}  // namespace aeroresp::api
