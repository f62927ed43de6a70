#pragma once
// A stored result parsed from the store in pieces (256 KiB at a time through a ResultReader),
// never read into one string first: the routes that present a result as CSV or figures hold
// only the parsed document, and a table goes out as it is written (http_exports.cpp).

#include <cstddef>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "server/store/job_store.hpp"

namespace aeroresp::server {

// The bytes read from the store at a time, by the JSON route and the parse alike.
inline constexpr std::size_t kStoredResultPiece = std::size_t{256} << 10;

// The result of job `id`, parsed incrementally (a SAX parse whose arrays keep no spare
// capacity); null when the job has no stored result. Throws ResultCorrupt before parsing a byte
// when its checksum does not match (the reader's first pass), std::runtime_error when the store
// cannot be read or the text is not JSON.
std::shared_ptr<const nlohmann::json> parse_stored_result(const JobStore& store, const std::string& id);

}  // namespace aeroresp::server
