#pragma once
// RFC 9457 problem details: the one error shape of the service, the CLI and the job runner.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

// Every problem type lives under this prefix; the slug names the kind of failure.
inline constexpr std::string_view kProblemTypePrefix = "https://aeroresp.dev/problems/";

// Bounds of a problem's echoed text (docs/security.md lists them).
inline constexpr std::size_t kMaxProblemDetailBytes = 1024;
inline constexpr std::size_t kMaxProblemPointerBytes = 256;

struct Problem {
  int status = 500;     // HTTP status the problem maps to
  std::string type;     // kProblemTypePrefix + slug
  std::string title;    // short, the same for every problem of this type
  std::string detail;   // this occurrence, in words
  std::string pointer;  // RFC 6901 JSON pointer into the request ("" = none)

  // {"type", "title", "status", "detail"} plus "pointer" when non-empty. Every string is valid
  // UTF-8 (invalid bytes shown as \xHH) and bounded: title and detail to kMaxProblemDetailBytes,
  // pointer to kMaxProblemPointerBytes (cut at a character boundary, "..." appended), so a
  // problem can always be encoded and never grows with a hostile key or value.
  nlohmann::json to_json() const;
};

// The problem type URI for a slug, e.g. "schema-violation".
std::string problem_type(std::string_view slug);

class ProblemError : public std::runtime_error {
 public:
  explicit ProblemError(Problem p);
  const Problem& problem() const { return problem_; }

 private:
  Problem problem_;
};

// Appends one reference token to a JSON pointer, escaping '~' and '/' (RFC 6901 §3).
std::string append_json_pointer(std::string_view pointer, std::string_view token);

}  // namespace aeroresp::api
