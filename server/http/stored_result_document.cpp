#include "server/http/stored_result_document.hpp"

#include <utility>

namespace aeroresp::server {

std::shared_ptr<const api::DeferredResult> parse_stored_result(const JobStore& store, const std::string& id,
                                                               std::size_t min_deferred) {
  std::shared_ptr<ResultReader> reader = store.open_result(id);
  if (!reader) return nullptr;
  const std::size_t size = reader->size();
  // One reader, used by one request at a time: a result with arrays left out is never kept
  // between requests (http_exports.cpp keeps only whole documents of small results).
  api::ResultBytes bytes = [reader = std::move(reader)](std::size_t offset, char* out, std::size_t n) {
    return reader->read(offset, out, n);
  };
  return api::DeferredResult::parse(std::move(bytes), size, min_deferred, min_deferred);
}

}  // namespace aeroresp::server
