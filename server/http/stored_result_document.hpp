#pragma once
// A stored result parsed from the store in pieces (256 KiB at a time through a ResultReader),
// never read into one string first, with its long arrays of numbers and of objects left in the
// store until a figure or a table reads them (api/outputs/deferred_result.hpp): the routes that present a
// result as CSV or figures hold the rest of the document and what they draw or write, and a
// table goes out as it is written (http_exports.cpp).

#include <cstddef>
#include <memory>
#include <string>

#include "api/outputs/deferred_result.hpp"
#include "server/store/job_store.hpp"

namespace aeroresp::server {

// The bytes read from the store at a time by the parse.
inline constexpr std::size_t kStoredResultPiece = api::kResultParsePiece;

// The result of job `id`, parsed incrementally (a SAX parse whose arrays keep no spare
// capacity), every array of numbers and nulls, and every array of objects, with at least
// `min_deferred` elements left out (0: none) and read again through the store's reader, which stays open with the result while
// any are; null when the job has no stored result. Throws ResultCorrupt before parsing a byte
// when its checksum does not match (the reader's first pass), std::runtime_error when the store
// cannot be read or the text is not JSON.
std::shared_ptr<const api::DeferredResult> parse_stored_result(const JobStore& store, const std::string& id,
                                                               std::size_t min_deferred);

}  // namespace aeroresp::server
