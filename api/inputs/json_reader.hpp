#pragma once
// The one reader of JSON that a client sent: a job body over HTTP or a job file
// given to the CLI. Bounded while it parses, not after: nesting deeper than max_depth or more
// than max_values values stop the parser at the value that crosses the limit, so 8 MiB of "["
// costs microseconds instead of seconds and hundreds of megabytes. The text must be UTF-8.

#include <cstddef>
#include <string_view>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

struct JsonReadLimits {
  std::size_t max_depth = 64;  // arrays and objects inside each other (the document is depth 1)
  // Values of any type, containers included. A job that carries the catalog's vehicle inline
  // has about 8,000; an 8 MiB body of "[0,0,..." would have 4 million.
  std::size_t max_values = 200000;
};

// Parses one JSON document (nothing but whitespace after it). Throws ProblemError 400 with
// "malformed-json" (not UTF-8, a syntax error, a number beyond a double; the detail names the
// byte, counted from 1), "json-too-deep" or "json-too-many-values" (the pointer names the value
// at which the limit was crossed). No message carries the parser library's own text.
nlohmann::json read_json(std::string_view text, const JsonReadLimits& limits = {});

}  // namespace aeroresp::api
