#pragma once
// JSON text for output. nlohmann's dump() throws type_error 316 on a string that is not valid
// UTF-8; a reply or a stored document must never fail that way (one 404 message built
// from a path with %ff aborted the server), so every dump that leaves the process goes through
// here: invalid bytes become U+FFFD instead of an exception.

#include <string>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

inline std::string dump_json(const nlohmann::json& value, int indent = -1) {
  return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace aeroresp::api
