// GCC 12 reports a false -Wrestrict inside libstdc++'s string code as inlined into valijson's
// JSON-pointer helpers (GCC bug 105329). The warning is attributed to char_traits.h, so it can only
// be silenced before the first standard header is read; it is off for this file only.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include "api/validation/schema_validation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "api/validation/problem.hpp"
#include "api/inputs/embedded_json.hpp"
#include "api/validation/problem_types.hpp"
#include "api/resources.hpp"

namespace aeroresp::api {
namespace {

constexpr std::string_view kSchemaDirectory = "schemas/";

[[noreturn]] void throw_internal(std::string detail) {
  throw_problem("internal", std::move(detail));
}

nlohmann::json parse_embedded_json(std::string_view resource_name) {
  const std::optional<std::string_view> text = resource(resource_name);
  if (!text) throw_internal("embedded schema '" + std::string(resource_name) + "' does not exist");
  try {
    return read_embedded_json(*text);
  } catch (const std::exception& e) {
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

// valijson's parser, its document URIs resolved without its URN test: the test is a regular
// expression compiled on first use, a tenth of what a one-job process spends validating. A
// reference that begins "urn:" (or "URN:") is taken as-is, as valijson takes a URN; the
// service's own schemas name files beside them.
class ServiceSchemaParser : public valijson::SchemaParser {
 public:
  using valijson::SchemaParser::SchemaParser;

 protected:
  std::optional<std::string> resolveDocumentUri(const std::optional<std::string>& scope,
                                                const std::optional<std::string>& uri) override {
    if (!uri) return scope;
    if (!scope || valijson::internal::uri::isUriAbsolute(*uri) || uri->rfind("urn:", 0) == 0 || uri->rfind("URN:", 0) == 0) {
      return uri;
    }
    return valijson::internal::uri::resolveRelativeUri(*scope, *uri);
  }
};

std::unique_ptr<valijson::Schema> load_schema(std::string_view resource_name) {
  const nlohmann::json document = parse_embedded_json(resource_name);
  auto schema = std::make_unique<valijson::Schema>();
  const auto fetch = [](const std::string& uri) -> const nlohmann::json* {
    const std::string referenced = resource_for_reference(uri);
    const std::optional<std::string_view> text = resource(referenced);
    if (!text) return nullptr;  // valijson reports the failed fetch with the URI
    return new nlohmann::json(read_embedded_json(*text));
  };
  const auto release = [](const nlohmann::json* fetched) { delete fetched; };
  try {
    ServiceSchemaParser parser(valijson::SchemaParser::kDraft7);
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
  static SchemaCache* const cache = new SchemaCache;  // never destroyed, as the vehicle catalog
  return *cache;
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

// ---- explaining a failure -----------------------------------------------------------------------
// valijson decides whether a document is valid. When it is not, its error list holds a summary at
// every level it unwinds through and the errors of every branch of a oneOf mixed together, with
// messages about constraints rather than fields. The explainer walks the document against the
// schema's own JSON instead and says, per field, what was expected: the type by name, the allowed
// values, the nearest known name for a misspelt property; for a oneOf or anyOf it reports only the
// branch the document evidently meant (chosen from its keys). It runs only after valijson has
// refused the document, so valid jobs never pay for it.

using nlohmann::json;

constexpr int kMaxSchemaDepth = 200;           // nested schemas; recursive $refs stop here
constexpr std::size_t kMaxFindings = 50;       // reported at most per document
constexpr std::size_t kMaxNamesListed = 24;    // known names listed for an unknown property
constexpr std::size_t kMaxHintBytes = 200;     // of a property's description quoted as a hint

// The schema documents as JSON, by resource name (parsed once; nodes never move).
class SchemaDocuments {
 public:
  const json& get(const std::string& resource_name) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = documents_.find(resource_name);
    if (found != documents_.end()) return found->second;
    return documents_.emplace(resource_name, parse_embedded_json(resource_name)).first->second;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, json, std::less<>> documents_;
};

SchemaDocuments& schema_documents() {
  static SchemaDocuments* const documents = new SchemaDocuments;  // never destroyed
  return *documents;
}

// A schema node and the resource its "#/..." references resolve in.
struct SchemaAt {
  const json* schema = nullptr;
  std::string resource;
};

struct SchemaFinding {
  std::string pointer;
  std::string message;
  std::string missing_property;    // a required property that is absent (pointer ends in it)
  std::string suggested_property;  // an unknown property's nearest known name
  // The members an if/then/else's condition reads, when the finding comes from its branch.
  std::vector<std::string> condition_properties;
};

std::string schema_lowercase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Optimal-string-alignment distance (Levenshtein with adjacent transpositions), case-blind.
std::size_t schema_name_distance(std::string_view a_text, std::string_view b_text) {
  const std::string a = schema_lowercase(a_text), b = schema_lowercase(b_text);
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1, 0));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

std::string schema_quoted(std::string_view name) {
  std::string out(1, '\'');
  out += name;
  out += '\'';
  return out;
}

std::string schema_value_text(const json& value) {
  std::string text = value.dump();
  constexpr std::size_t kMaxShown = 40;
  if (text.size() > kMaxShown) text = text.substr(0, kMaxShown) + "...";
  return text;
}

std::string schema_number_text(const json& value) {
  return value.is_number() ? value.dump() : schema_value_text(value);
}

std::string schema_kind_of(const json& value) {
  if (value.is_null()) return "null";
  if (value.is_boolean()) return "a boolean";
  if (value.is_number_integer() || value.is_number_unsigned()) return "an integer";
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_array()) return "an array";
  return "an object";
}

bool schema_is_integral(const json& value) {
  // As valijson judges it: a number written with a fraction or an exponent (1.0, 1e9) is not an
  // integer, whatever its value, so the explanation never contradicts the refusal.
  return value.is_number_integer() || value.is_number_unsigned();
}

bool schema_type_matches(std::string_view type, const json& value) {
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "string") return value.is_string();
  if (type == "boolean") return value.is_boolean();
  if (type == "null") return value.is_null();
  if (type == "number") return value.is_number();
  if (type == "integer") return schema_is_integral(value);
  return true;  // an unknown type name is the schema's problem, not the document's
}

// The element count of a UTF-8 string in code points (minLength/maxLength count characters).
std::size_t schema_code_points(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

class SchemaExplainer {
 public:
  std::vector<SchemaFinding> explain(const json& document, std::string_view root_resource) {
    const std::string resource(root_resource);
    std::vector<SchemaFinding> findings;
    check({&schema_documents().get(resource), resource}, document, "", findings, 0);
    return tidy(std::move(findings));
  }

 private:
  // The properties declared around the object at a pointer, innermost last: a required property
  // named in a sub-schema (a oneOf branch's "required") is described by its parent's properties.
  struct PropertiesInScope {
    std::string pointer;
    SchemaAt properties;
  };

  // What a branch of a oneOf/anyOf says about an object: the names it knows, the names it
  // requires (in any of its own branches) and the constant values it demands of a property.
  struct BranchNames {
    std::set<std::string> known;
    std::set<std::string> required;
    std::map<std::string, std::vector<const json*>> constants;
  };

  SchemaAt resolve(const std::string& reference, const std::string& base) {
    const std::size_t hash = reference.find('#');
    const std::string file = reference.substr(0, hash);
    const std::string fragment = hash == std::string::npos ? std::string() : reference.substr(hash + 1);
    const std::string resource = file.empty() ? base : resource_for_reference(file);
    const json& document = schema_documents().get(resource);
    if (fragment.empty()) return {&document, resource};
    return {&document.at(json::json_pointer(fragment)), resource};
  }

  // Follows $ref until a schema with content.
  SchemaAt dereference(SchemaAt at, int depth = 0) {
    while (at.schema->is_object() && depth < kMaxSchemaDepth) {
      const auto ref = at.schema->find("$ref");
      if (ref == at.schema->end() || !ref->is_string()) break;
      at = resolve(ref->get<std::string>(), at.resource);
      ++depth;
    }
    return at;
  }

  SchemaAt child(const SchemaAt& parent, const json& schema) const { return {&schema, parent.resource}; }

  const std::regex& regex_for(const std::string& pattern) {
    auto found = regexes_.find(pattern);
    if (found == regexes_.end()) found = regexes_.emplace(pattern, std::regex(pattern, std::regex::ECMAScript)).first;
    return found->second;
  }

  bool passes(const SchemaAt& at, const json& value, int depth) {
    std::vector<SchemaFinding> scratch;
    const std::size_t saved = limit_;
    limit_ = 1;
    check(at, value, "", scratch, depth);
    limit_ = saved;
    return scratch.empty();
  }

  std::size_t count_findings(const SchemaAt& at, const json& value, const std::string& pointer, int depth) {
    std::vector<SchemaFinding> scratch;
    check(at, value, pointer, scratch, depth);
    return scratch.size();
  }

  // "an array of numbers", "a number or an object", ... for the schema's "type".
  std::string expected_of(const SchemaAt& at_in, int depth = 0) {
    const SchemaAt at = dereference(at_in);
    const json& s = *at.schema;
    if (!s.is_object() || depth > 3) return "a value";
    const auto type = s.find("type");
    if (type == s.end()) {
      if (const auto e = s.find("enum"); e != s.end() && e->is_array()) return "one of " + values_list(*e);
      if (const auto c = s.find("const"); c != s.end()) return schema_value_text(*c);
      return "a value";
    }
    std::vector<std::string> types;
    if (type->is_string()) types.push_back(type->get<std::string>());
    if (type->is_array()) {
      for (const json& t : *type) {
        if (t.is_string()) types.push_back(t.get<std::string>());
      }
    }
    std::string out;
    for (const std::string& t : types) {
      if (!out.empty()) out += " or ";
      if (t == "array") {
        out += "an array";
        const auto items = s.find("items");
        if (items != s.end() && items->is_object()) {
          const std::string item = expected_of(child(at, *items), depth + 1);
          if (item == "a number") out += " of numbers";
          else if (item == "an integer") out += " of integers";
          else if (item == "a string") out += " of strings";
          else if (item == "an object") out += " of objects";
          else if (item != "a value") out += " of " + item;
        }
      } else if (t == "object") {
        out += "an object";
      } else if (t == "integer") {
        out += "an integer";
      } else if (t == "boolean") {
        out += "true or false";
      } else if (t == "null") {
        out += "null";
      } else {
        out += "a " + t;
      }
    }
    return out.empty() ? "a value" : out;
  }

  static std::string values_list(const json& values) {
    std::string out;
    for (const json& v : values) out += (out.empty() ? "" : ", ") + schema_value_text(v);
    return out;
  }

  // A hint for a property the document must add: its allowed values, or its type and the first
  // sentence of its description.
  std::string hint_for(const std::string& pointer, const std::string& name) {
    for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
      if (it->pointer != pointer) continue;
      const json& properties = *it->properties.schema;
      const auto found = properties.find(name);
      if (found == properties.end()) continue;
      const SchemaAt property = dereference(child(it->properties, *found));
      const json& s = *property.schema;
      if (!s.is_object()) return "";
      if (const auto e = s.find("enum"); e != s.end() && e->is_array()) return "one of " + values_list(*e);
      std::string hint = expected_of(property);
      std::string description;
      if (const auto d = found->find("description"); found->is_object() && d != found->end() && d->is_string()) {
        description = d->get<std::string>();
      } else if (const auto d2 = s.find("description"); d2 != s.end() && d2->is_string()) {
        description = d2->get<std::string>();
      }
      if (hint == "a value") hint.clear();
      if (!description.empty()) {
        const std::size_t stop = description.find(". ");
        if (stop != std::string::npos) description.erase(stop);
        while (!description.empty() && description.back() == '.') description.pop_back();
        if (description.size() > kMaxHintBytes) description = description.substr(0, kMaxHintBytes) + "...";
        hint += (hint.empty() ? "" : "; ") + description;
      }
      return hint;
    }
    return "";
  }

  void add(std::vector<SchemaFinding>& out, std::string pointer, std::string message) {
    out.push_back({std::move(pointer), std::move(message), "", ""});
  }

  void add_missing(std::vector<SchemaFinding>& out, const std::string& pointer, const std::string& name,
                   std::string message) {
    const std::string hint = hint_for(pointer, name);
    if (!hint.empty()) message += ": " + hint;
    out.push_back({append_json_pointer(pointer, name), std::move(message), name, "", condition_properties_});
  }

  void collect_names(const SchemaAt& at_in, BranchNames& names, int depth) {
    if (depth > 16) return;
    const SchemaAt at = dereference(at_in);
    const json& s = *at.schema;
    if (!s.is_object()) return;
    if (const auto p = s.find("properties"); p != s.end() && p->is_object()) {
      for (const auto& [name, property] : p->items()) {
        names.known.insert(name);
        const SchemaAt resolved = dereference(child(at, property));
        if (!resolved.schema->is_object()) continue;
        if (const auto c = resolved.schema->find("const"); c != resolved.schema->end()) {
          names.constants[name].push_back(&*c);
        } else if (const auto e = resolved.schema->find("enum"); e != resolved.schema->end() && e->is_array() && e->size() == 1) {
          names.constants[name].push_back(&e->front());
        }
      }
    }
    if (const auto r = s.find("required"); r != s.end() && r->is_array()) {
      for (const json& name : *r) {
        if (!name.is_string()) continue;
        names.known.insert(name.get<std::string>());
        names.required.insert(name.get<std::string>());
      }
    }
    if (const auto d = s.find("dependencies"); d != s.end() && d->is_object()) {
      for (const auto& [name, needs] : d->items()) {
        names.known.insert(name);
        if (needs.is_array()) {
          for (const json& n : needs) {
            if (n.is_string()) names.known.insert(n.get<std::string>());
          }
        }
      }
    }
    for (const char* combinator : {"allOf", "anyOf", "oneOf"}) {
      if (const auto c = s.find(combinator); c != s.end() && c->is_array()) {
        for (const json& branch : *c) collect_names(child(at, branch), names, depth + 1);
      }
    }
    for (const char* conditional : {"if", "then", "else"}) {
      if (const auto c = s.find(conditional); c != s.end()) collect_names(child(at, *c), names, depth + 1);
    }
  }

  // The branch of a oneOf/anyOf the document evidently meant: one whose type fits; then the one
  // the document contradicts least, counting each key the branch does not know (nor a near
  // spelling of it) once and each constant it demands otherwise (a discriminator such as
  // "builder": "step", which the document states outright) twice; then the one that requires
  // the most of the keys given, knows the most, and has the fewest broken rules; the first such.
  std::size_t choose_branch(const SchemaAt& at, const json& branches, const json& value, const std::string& pointer,
                            int depth) {
    struct Score {
      int type_fits = 0;
      long contradictions = 0, required_present = 0, known_keys = 0, findings = 0;
      auto key() const { return std::make_tuple(type_fits, -contradictions, required_present, known_keys, -findings); }
    };
    std::size_t best = 0;
    std::optional<Score> best_score;
    for (std::size_t i = 0; i < branches.size(); ++i) {
      const SchemaAt branch = dereference(child(at, branches[i]));
      Score score;
      score.type_fits = 1;
      if (const json& s = *branch.schema; s.is_object()) {
        if (const auto type = s.find("type"); type != s.end()) {
          bool fits = false;
          if (type->is_string()) fits = schema_type_matches(type->get<std::string>(), value);
          if (type->is_array()) {
            for (const json& t : *type) fits = fits || (t.is_string() && schema_type_matches(t.get<std::string>(), value));
          }
          score.type_fits = fits ? 1 : 0;
        }
      }
      if (value.is_object()) {
        BranchNames names;
        collect_names(branch, names, 0);
        for (const auto& [key, member] : value.items()) {
          if (const auto c = names.constants.find(key); c != names.constants.end()) {
            // (a reference, not the binding itself: clang 14 cannot capture structured bindings)
            const json& member_value = member;
            const bool agrees = std::any_of(c->second.begin(), c->second.end(), [&](const json* v) { return *v == member_value; });
            if (!agrees) score.contradictions += 2;
          }
          if (names.known.count(key) != 0) {
            ++score.known_keys;
            if (names.required.count(key) != 0) ++score.required_present;
          } else if (!nearest_known_name(key, names.known)) {
            ++score.contradictions;
          }
        }
      }
      score.findings = static_cast<long>(count_findings(child(at, branches[i]), value, pointer, depth + 1));
      if (!best_score || score.key() > best_score->key()) {
        best = i;
        best_score = score;
      }
    }
    return best;
  }

  static std::optional<std::string> nearest_known_name(const std::string& name, const std::set<std::string>& known) {
    return nearest_name(name, std::vector<std::string>(known.begin(), known.end()));
  }

  void check_branches(const SchemaAt& at, const json& branches, const json& value, const std::string& pointer,
                      std::vector<SchemaFinding>& out, int depth, bool exactly_one) {
    if (!branches.is_array() || branches.empty()) return;
    std::size_t passing = 0;
    for (const json& branch : branches) passing += passes(child(at, branch), value, depth + 1) ? 1 : 0;
    if (exactly_one ? passing == 1 : passing >= 1) return;
    if (passing > 1) {
      add(out, pointer, "fits more than one of the allowed forms; remove the fields of all but one");
      return;
    }
    if (limit_ <= 1) {
      add(out, pointer, "fits none of the allowed forms");
      return;
    }
    // A value of a type no branch takes: say which types are taken.
    std::vector<std::string> expected;
    bool some_type_fits = false;
    for (const json& branch : branches) {
      const SchemaAt b = dereference(child(at, branch));
      const auto type = b.schema->is_object() ? b.schema->find("type") : b.schema->end();
      if (!b.schema->is_object() || type == b.schema->end()) {
        some_type_fits = true;
        break;
      }
      bool fits = false;
      if (type->is_string()) fits = schema_type_matches(type->get<std::string>(), value);
      if (type->is_array()) {
        for (const json& t : *type) fits = fits || (t.is_string() && schema_type_matches(t.get<std::string>(), value));
      }
      if (fits) {
        some_type_fits = true;
        break;
      }
      const std::string e = expected_of(b);
      if (std::find(expected.begin(), expected.end(), e) == expected.end()) expected.push_back(e);
    }
    if (!some_type_fits && !expected.empty()) {
      std::string text;
      for (const std::string& e : expected) text += (text.empty() ? "" : " or ") + e;
      add(out, pointer, "expected " + text + ", got " + schema_kind_of(value));
      return;
    }
    const std::size_t chosen = choose_branch(at, branches, value, pointer, depth);
    const std::size_t before = out.size();
    check(child(at, branches[chosen]), value, pointer, out, depth + 1);
    if (out.size() == before) add(out, pointer, "fits none of the allowed forms");
  }

  void check_number(const json& s, const json& value, const std::string& pointer, std::vector<SchemaFinding>& out) {
    const double x = value.get<double>();
    const auto bound = [&](const char* keyword) -> const json* {
      const auto b = s.find(keyword);
      return b != s.end() && b->is_number() ? &*b : nullptr;
    };
    if (const json* b = bound("minimum"); b && x < b->get<double>()) {
      add(out, pointer, "must be at least " + schema_number_text(*b));
    }
    if (const json* b = bound("exclusiveMinimum"); b && !(x > b->get<double>())) {
      add(out, pointer, "must be greater than " + schema_number_text(*b));
    }
    if (const json* b = bound("maximum"); b && x > b->get<double>()) {
      add(out, pointer, "must be at most " + schema_number_text(*b));
    }
    if (const json* b = bound("exclusiveMaximum"); b && !(x < b->get<double>())) {
      add(out, pointer, "must be less than " + schema_number_text(*b));
    }
    if (const json* b = bound("multipleOf"); b && b->get<double>() > 0.0) {
      const double q = x / b->get<double>();
      if (std::abs(q - std::round(q)) > 1e-9 * std::max(1.0, std::abs(q))) {
        add(out, pointer, "must be a multiple of " + schema_number_text(*b));
      }
    }
  }

  void check_string(const SchemaAt& at, const json& value, const std::string& pointer, std::vector<SchemaFinding>& out) {
    const json& s = *at.schema;
    const std::string& text = value.get_ref<const std::string&>();
    const std::size_t length = schema_code_points(text);
    if (const auto m = s.find("minLength"); m != s.end() && m->is_number_unsigned() && length < m->get<std::size_t>()) {
      add(out, pointer, m->get<std::size_t>() == 1 ? "must not be empty"
                                                  : "must have at least " + m->dump() + " characters");
    }
    if (const auto m = s.find("maxLength"); m != s.end() && m->is_number_unsigned() && length > m->get<std::size_t>()) {
      add(out, pointer, "must have at most " + m->dump() + " characters");
    }
    if (const auto p = s.find("pattern"); p != s.end() && p->is_string()) {
      if (!std::regex_search(text, regex_for(p->get<std::string>()))) {
        add(out, pointer, "does not have the form the field takes (pattern " + p->get<std::string>() + ")");
      }
    }
  }

  void check_array(const SchemaAt& at, const json& value, const std::string& pointer, std::vector<SchemaFinding>& out,
                   int depth) {
    const json& s = *at.schema;
    if (const auto m = s.find("minItems"); m != s.end() && m->is_number_unsigned() && value.size() < m->get<std::size_t>()) {
      add(out, pointer, "needs at least " + m->dump() + (m->get<std::size_t>() == 1 ? " item" : " items") + ", has " +
                            std::to_string(value.size()));
    }
    if (const auto m = s.find("maxItems"); m != s.end() && m->is_number_unsigned() && value.size() > m->get<std::size_t>()) {
      add(out, pointer, "takes at most " + m->dump() + " items, has " + std::to_string(value.size()));
    }
    if (const auto u = s.find("uniqueItems"); u != s.end() && u->is_boolean() && u->get<bool>()) {
      bool repeated = false;  // the first repeat is enough to say what is wrong
      for (std::size_t i = 1; i < value.size() && !repeated; ++i) {
        for (std::size_t j = 0; j < i && !repeated; ++j) {
          if (value[i] == value[j]) {
            add(out, pointer, "item " + std::to_string(i) + " repeats item " + std::to_string(j) + "; the items must be distinct");
            repeated = true;
          }
        }
      }
    }
    const auto items = s.find("items");
    if (items != s.end()) {
      if (items->is_array()) {
        for (std::size_t i = 0; i < value.size() && i < items->size() && out.size() < limit_; ++i) {
          check(child(at, (*items)[i]), value[i], append_json_pointer(pointer, std::to_string(i)), out, depth + 1);
        }
        if (const auto extra = s.find("additionalItems"); extra != s.end()) {
          for (std::size_t i = items->size(); i < value.size() && out.size() < limit_; ++i) {
            check(child(at, *extra), value[i], append_json_pointer(pointer, std::to_string(i)), out, depth + 1);
          }
        }
      } else {
        for (std::size_t i = 0; i < value.size() && out.size() < limit_; ++i) {
          check(child(at, *items), value[i], append_json_pointer(pointer, std::to_string(i)), out, depth + 1);
        }
      }
    }
    if (const auto c = s.find("contains"); c != s.end()) {
      const bool any = std::any_of(value.begin(), value.end(), [&](const json& v) { return passes(child(at, *c), v, depth + 1); });
      if (!any) add(out, pointer, "needs an item that is " + expected_of(child(at, *c)));
    }
  }

  void check_object(const SchemaAt& at, const json& value, const std::string& pointer, std::vector<SchemaFinding>& out,
                    int depth) {
    const json& s = *at.schema;
    if (const auto r = s.find("required"); r != s.end() && r->is_array()) {
      for (const json& name : *r) {
        if (name.is_string() && !value.contains(name.get<std::string>())) {
          const std::string& missing = name.get<std::string>();
          add_missing(out, pointer, missing,
                      !required_with_.empty() && required_with_pointer_ == pointer
                          ? schema_quoted(missing) + " is required with " + schema_quoted(required_with_)
                          : "missing required property " + schema_quoted(missing));
        }
      }
    }
    if (const auto d = s.find("dependencies"); d != s.end() && d->is_object()) {
      for (const auto& [name, needs] : d->items()) {
        if (!value.contains(name)) continue;
        if (needs.is_array()) {
          for (const json& n : needs) {
            if (n.is_string() && !value.contains(n.get<std::string>())) {
              add_missing(out, pointer, n.get<std::string>(),
                          schema_quoted(n.get<std::string>()) + " is required with " + schema_quoted(name));
            }
          }
        } else {
          check(child(at, needs), value, pointer, out, depth + 1);
        }
      }
    }
    if (const auto n = s.find("propertyNames"); n != s.end()) {
      for (const auto& [name, member] : value.items()) {
        std::vector<SchemaFinding> about_name;
        check(child(at, *n), json(name), "", about_name, depth + 1);
        if (!about_name.empty()) {
          add(out, append_json_pointer(pointer, name), "the name " + schema_quoted(name) + " " + about_name.front().message);
        }
      }
    }
    const auto properties = s.find("properties");
    const auto patterns = s.find("patternProperties");
    for (const auto& [name, member] : value.items()) {
      if (out.size() >= limit_) return;
      bool declared = false;
      if (properties != s.end() && properties->is_object()) {
        if (const auto p = properties->find(name); p != properties->end()) {
          declared = true;
          check(child(at, *p), member, append_json_pointer(pointer, name), out, depth + 1);
        }
      }
      if (patterns != s.end() && patterns->is_object()) {
        for (const auto& [pattern, schema] : patterns->items()) {
          if (std::regex_search(name, regex_for(pattern))) {
            declared = true;
            check(child(at, schema), member, append_json_pointer(pointer, name), out, depth + 1);
          }
        }
      }
      if (declared) continue;
      const auto extra = s.find("additionalProperties");
      if (extra == s.end()) continue;
      if (extra->is_boolean() && !extra->get<bool>()) {
        std::vector<std::string> names;
        if (properties != s.end() && properties->is_object()) {
          for (const auto& [known, unused] : properties->items()) names.push_back(known);
        }
        unknown_property(out, pointer, name, names);
      } else {
        check(child(at, *extra), member, append_json_pointer(pointer, name), out, depth + 1);
      }
    }
    if (const auto m = s.find("minProperties"); m != s.end() && m->is_number_unsigned() && value.size() < m->get<std::size_t>()) {
      add(out, pointer, "needs at least " + m->dump() + (m->get<std::size_t>() == 1 ? " member" : " members"));
    }
    if (const auto m = s.find("maxProperties"); m != s.end() && m->is_number_unsigned() && value.size() > m->get<std::size_t>()) {
      add(out, pointer, "takes at most " + m->dump() + " members");
    }
  }

  void unknown_property(std::vector<SchemaFinding>& out, const std::string& pointer, const std::string& name,
                        const std::vector<std::string>& known) {
    std::string message = "unknown property " + schema_quoted(name);
    const std::optional<std::string> nearest = nearest_name(name, known);
    if (nearest) {
      message += "; did you mean " + schema_quoted(*nearest) + "?";
    } else if (!known.empty()) {
      message += " (known here: ";
      for (std::size_t i = 0; i < known.size() && i < kMaxNamesListed; ++i) message += (i == 0 ? "" : ", ") + known[i];
      if (known.size() > kMaxNamesListed) message += ", ...";
      message += ")";
    } else {
      message += " (this object takes no properties)";
    }
    out.push_back({append_json_pointer(pointer, name), std::move(message), "", nearest.value_or("")});
  }

  void check(const SchemaAt& at, const json& value, const std::string& pointer, std::vector<SchemaFinding>& out, int depth) {
    if (out.size() >= limit_) return;
    if (depth > kMaxSchemaDepth) throw std::runtime_error("schema nesting too deep to explain");
    const json& s = *at.schema;
    if (s.is_boolean()) {
      if (!s.get<bool>()) add(out, pointer, "no value is allowed here");
      return;
    }
    if (!s.is_object()) return;
    if (const auto ref = s.find("$ref"); ref != s.end() && ref->is_string()) {
      check(resolve(ref->get<std::string>(), at.resource), value, pointer, out, depth + 1);  // draft-07: siblings ignored
      return;
    }
    // A value of the wrong type breaks every other rule of this schema; say only that.
    if (const auto type = s.find("type"); type != s.end()) {
      bool fits = false;
      if (type->is_string()) fits = schema_type_matches(type->get<std::string>(), value);
      if (type->is_array()) {
        for (const json& t : *type) fits = fits || (t.is_string() && schema_type_matches(t.get<std::string>(), value));
      }
      if (!fits) {
        add(out, pointer, "expected " + expected_of(at) + ", got " + schema_kind_of(value));
        return;
      }
    }
    if (const auto e = s.find("enum"); e != s.end() && e->is_array()) {
      if (std::find(e->begin(), e->end(), value) == e->end()) {
        std::string message = "must be one of " + values_list(*e);
        if (value.is_string()) {
          std::vector<std::string> words;
          for (const json& v : *e) {
            if (v.is_string()) words.push_back(v.get<std::string>());
          }
          if (const auto nearest = nearest_name(value.get<std::string>(), words)) {
            message += "; did you mean " + schema_quoted(*nearest) + "?";
          }
        }
        add(out, pointer, std::move(message));
      }
    }
    if (const auto c = s.find("const"); c != s.end() && value != *c) add(out, pointer, "must be " + schema_value_text(*c));
    if (value.is_number()) check_number(s, value, pointer, out);
    if (value.is_string()) check_string(at, value, pointer, out);
    if (value.is_array()) check_array(at, value, pointer, out, depth);
    if (value.is_object()) {
      const auto properties = s.find("properties");
      const bool scoped = properties != s.end() && properties->is_object();
      if (scoped) scope_.push_back({pointer, child(at, *properties)});
      check_object(at, value, pointer, out, depth);
      if (const auto all = s.find("allOf"); all != s.end() && all->is_array()) {
        for (const json& branch : *all) check(child(at, branch), value, pointer, out, depth + 1);
      }
      check_combinators(at, value, pointer, out, depth);
      if (scoped) scope_.pop_back();
      return;
    }
    if (const auto all = s.find("allOf"); all != s.end() && all->is_array()) {
      for (const json& branch : *all) check(child(at, branch), value, pointer, out, depth + 1);
    }
    check_combinators(at, value, pointer, out, depth);
  }

  void check_combinators(const SchemaAt& at, const json& value, const std::string& pointer,
                         std::vector<SchemaFinding>& out, int depth) {
    const json& s = *at.schema;
    if (const auto any = s.find("anyOf"); any != s.end()) check_branches(at, *any, value, pointer, out, depth, false);
    if (const auto one = s.find("oneOf"); one != s.end()) check_branches(at, *one, value, pointer, out, depth, true);
    if (const auto n = s.find("not"); n != s.end() && passes(child(at, *n), value, depth + 1)) {
      add(out, pointer, "must not be " + expected_of(child(at, *n)));
    }
    if (const auto condition = s.find("if"); condition != s.end()) {
      const bool holds = passes(child(at, *condition), value, depth + 1);
      const auto branch = s.find(holds ? "then" : "else");
      if (branch == s.end()) return;
      // "if it has X then it needs Y" reads as "Y is required with X".
      const std::string saved = required_with_;
      const auto given = condition->is_object() ? condition->find("required") : condition->end();
      // (the condition may also declare the member under "properties", as linters ask)
      const bool only_required = condition->is_object() &&
                                 condition->size() == (condition->contains("properties") ? 2u : 1u);
      if (holds && only_required && given != condition->end() && given->is_array() &&
          given->size() == 1 && given->front().is_string()) {
        required_with_ = given->front().get<std::string>();
        required_with_pointer_ = pointer;
      }
      const std::vector<std::string> saved_condition = condition_properties_;
      if (condition->is_object()) {
        if (const auto props = condition->find("properties"); props != condition->end() && props->is_object()) {
          for (const auto& [name, sub] : props->items()) condition_properties_.push_back(name);
        }
        if (given != condition->end() && given->is_array()) {
          for (const json& name : *given) {
            if (name.is_string()) condition_properties_.push_back(name.get<std::string>());
          }
        }
      }
      check(child(at, *branch), value, pointer, out, depth + 1);
      condition_properties_ = saved_condition;
      required_with_ = saved;
    }
  }

  // One finding per field; a property reported missing because the document misspelt it (the
  // unknown name's suggestion) is the same mistake, said once at the misspelt name. What the
  // document wrote wrong comes before what it left out.
  static std::vector<SchemaFinding> tidy(std::vector<SchemaFinding> findings) {
    std::stable_partition(findings.begin(), findings.end(),
                          [](const SchemaFinding& f) { return f.missing_property.empty(); });
    std::vector<SchemaFinding> out;
    for (const SchemaFinding& f : findings) {
      if (!f.missing_property.empty()) {
        const std::string parent = f.pointer.substr(0, f.pointer.rfind('/'));
        const bool misspelt = std::any_of(findings.begin(), findings.end(), [&](const SchemaFinding& g) {
          if (g.suggested_property.empty() || g.pointer.substr(0, g.pointer.rfind('/')) != parent) return false;
          // Missing because of the misspelling itself, or required by a condition on the
          // misspelt member (the document meant to set it, so the branch taken is a guess).
          return g.suggested_property == f.missing_property ||
                 std::find(f.condition_properties.begin(), f.condition_properties.end(), g.suggested_property) !=
                     f.condition_properties.end();
        });
        if (misspelt) continue;
      }
      const bool seen = std::any_of(out.begin(), out.end(), [&](const SchemaFinding& g) { return g.pointer == f.pointer; });
      if (!seen) out.push_back(f);
    }
    return out;
  }

  std::size_t limit_ = kMaxFindings;
  std::vector<std::string> condition_properties_;  // what the if/then/else being checked reads
  std::string required_with_;          // the property an if/then's requirement depends on, if any
  std::string required_with_pointer_;  // the object it applies to
  std::vector<PropertiesInScope> scope_;
  std::map<std::string, std::regex> regexes_;
};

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

std::optional<std::string> nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
  // Up to one edit in a short name, two in a medium one, three in a long one; a name that lacks
  // or adds a unit suffix ("heading" for "heading_deg") counts as near too. A name of three
  // characters or fewer has too many neighbours ("mph" is one letter from "mps") for a guess:
  // only its case may differ.
  const std::size_t allowed = name.size() <= 3 ? 0 : name.size() <= 4 ? 1 : name.size() <= 10 ? 2 : 3;
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& candidate : candidates) {
    if (candidate == name) continue;
    std::size_t d = schema_name_distance(name, candidate);
    const std::string with_suffix = std::string(name) + "_";
    if (d > allowed && (candidate.rfind(with_suffix, 0) == 0 || name.rfind(candidate + "_", 0) == 0)) d = allowed;
    if (d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  return best;
}

void validate_against_schema(const nlohmann::json& document, std::string_view schema_resource) {
  const valijson::Schema& schema = schema_cache().get(schema_resource);
  // What valijson::Validator does, with its cache of compiled patterns kept per thread (a
  // std::regex is read-only while it matches): compiled once a thread, not once a request.
  thread_local std::unordered_map<std::string, std::regex> patterns;
  valijson::ValidationResults results;
  std::optional<nlohmann::json> saturated;
  if (has_huge_unsigned(document)) saturate_huge_unsigned(saturated.emplace(document));
  const valijson::adapters::NlohmannJsonAdapter target(saturated ? *saturated : document);
  valijson::ValidationVisitor<valijson::adapters::NlohmannJsonAdapter> visitor(
      target, std::vector<std::string>(1, "<root>"), /*strictTypes=*/true, &results, patterns);
  if (visitor.validateSchema(schema)) return;

  // The explainer's findings when it has any; valijson's own errors if it finds none (a rule the
  // explainer reads differently) or cannot read the schema.
  std::vector<SchemaFinding> findings;
  try {
    findings = SchemaExplainer().explain(document, schema_resource);
  } catch (const std::exception&) {
    findings.clear();
  }
  if (!findings.empty()) {
    const auto sentence = [](std::string text) {
      if (!text.empty() && text.back() != '.' && text.back() != '?') text += '.';
      return text;
    };
    const SchemaFinding& primary = findings.front();
    std::string detail = sentence(describe_field(document, primary.pointer) + ": " + primary.message);
    if (findings.size() > 1) {
      detail += " Also:";
      for (std::size_t i = 1; i < findings.size(); ++i) {
        detail += " '" + findings[i].pointer + "': " + sentence(findings[i].message);
      }
    }
    throw_problem("schema-violation", std::move(detail), primary.pointer);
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
  throw_problem("schema-violation", std::move(detail), primary.pointer);
}

}  // namespace aeroresp::api
