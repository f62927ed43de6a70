#pragma once
// The reader of the service's own JSON documents: those compiled into the programs
// (api/resources.hpp: the catalog's entries, the schemas) and the request text the server sends
// a worker (written by the server from a request it had read and checked at submission, with a
// parent's shard results as its workers wrote them). They are trusted and well formed, so this
// reader skips
// what read_json does for a client's text (limits, duplicate keys, UTF-8 checks, messages) and
// reads numbers with std::from_chars: several times nlohmann::json::parse's speed, which matters
// because every process that names a catalog vehicle reads its 133 kB document first.
//
// The tree is the one nlohmann::json::parse builds from the same text, value for value and
// type for type (an integer without fraction or exponent is unsigned, or signed when negative,
// and a double when it does not fit; a duplicate key keeps its last value;
// EmbeddedJson.EveryEmbeddedDocumentReadsAsNlohmannReadsIt).

#include <optional>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

// Throws std::invalid_argument at the first byte that is not JSON (a defect of the build).
nlohmann::json read_embedded_json(std::string_view text);

// Skimming without building the tree, so that a process reads of a large document only the
// parts it uses (a catalog vehicle's one band of eight). A member's name is the text between its
// quotes as written (the service's own documents have no escapes in names); a value is its
// text, spaces trimmed, ready for read_embedded_json. Both throw std::invalid_argument when the
// text is not an object or an array of well-formed values.
struct EmbeddedMember {
  std::string_view name;
  std::string_view value;
};
std::vector<EmbeddedMember> embedded_object_members(std::string_view object_text);
// The same, and in the same pass the elements of the first member called `array_name` that is
// an array (none when there is no such member).
std::vector<EmbeddedMember> embedded_object_members(std::string_view object_text, std::string_view array_name,
                                                    std::vector<std::string_view>& elements);
// The value of the object's first member called `name`, skimming no further; nullopt if none.
std::optional<std::string_view> embedded_object_member(std::string_view object_text, std::string_view name);
std::vector<std::string_view> embedded_array_elements(std::string_view array_text);

}  // namespace aeroresp::api
