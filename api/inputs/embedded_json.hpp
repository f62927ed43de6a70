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

#include <string_view>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

// Throws std::invalid_argument at the first byte that is not JSON (a defect of the build).
nlohmann::json read_embedded_json(std::string_view text);

}  // namespace aeroresp::api
