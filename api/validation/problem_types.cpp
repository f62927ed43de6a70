#include "api/validation/problem_types.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace aeroresp::api {
namespace {

// Sorted by slug (find_problem_type searches it by bisection; the test checks the order).
constexpr std::array kProblemTypes = {
    ProblemType{"bad-request", 400, "Bad request"},
    ProblemType{"duplicate-key", 400, "Duplicate key in JSON"},
    ProblemType{"http-error", 400, "HTTP error"},
    ProblemType{"idempotency-conflict", 409, "Idempotency key reused"},
    ProblemType{"internal", 500, "Internal error"},
    ProblemType{"invalid-utf8", 400, "Request is not UTF-8"},
    ProblemType{"invalid-value", 422, "Invalid value"},
    ProblemType{"job-cancelled", 409, "Job cancelled"},
    ProblemType{"job-not-finished", 409, "Job not finished"},
    ProblemType{"job-too-large", 422, "Job too large"},
    ProblemType{"json-too-deep", 400, "JSON nested too deeply"},
    ProblemType{"json-too-many-values", 400, "JSON has too many values"},
    ProblemType{"length-required", 411, "Length required"},
    ProblemType{"malformed-json", 400, "Job is not valid JSON"},
    ProblemType{"method-not-allowed", 405, "Method not allowed"},
    ProblemType{"no-cache", 404, "No cache"},
    ProblemType{"non-finite-result", 422, "Result not finite"},
    ProblemType{"not-acceptable", 406, "Not acceptable"},
    ProblemType{"not-found", 404, "Not found"},
    ProblemType{"not-implemented", 501, "Not implemented"},
    ProblemType{"payload-too-large", 413, "Payload too large"},
    ProblemType{"queue-full", 429, "Queue full"},
    ProblemType{"range-not-satisfiable", 416, "Range not satisfiable"},
    ProblemType{"read-only-store", 503, "Store is read-only"},
    ProblemType{"result-corrupt", 500, "Stored result is damaged"},
    ProblemType{"result-too-large", 422, "Result too large"},
    ProblemType{"schema-violation", 422, "Job does not match its schema"},
    ProblemType{"service-unavailable", 503, "Service unavailable"},
    ProblemType{"storage-full", 507, "Storage full"},
    ProblemType{"store-busy", 503, "Store busy"},
    ProblemType{"store-replaced", 503, "Database file replaced"},
    ProblemType{"store-unavailable", 503, "Store unavailable"},
    ProblemType{"too-many-requests", 429, "Too many requests"},
    ProblemType{"too-many-streams", 503, "Too many event streams"},
    ProblemType{"unauthorized", 401, "Unauthorized"},
    ProblemType{"unknown-band", 422, "Unknown flight-time band"},
    ProblemType{"unknown-job", 404, "Unknown job"},
    ProblemType{"unknown-kind", 422, "Unknown job kind"},
    ProblemType{"unknown-plot", 404, "Unknown plot"},
    ProblemType{"unknown-schema", 404, "Unknown schema"},
    ProblemType{"unknown-surface", 404, "Unknown surface"},
    ProblemType{"unknown-table", 404, "Unknown table"},
    ProblemType{"unknown-vehicle", 404, "Unknown vehicle"},
    ProblemType{"unknown-wind", 404, "Unknown wind profile"},
    ProblemType{"unreadable-file", 400, "Cannot read the job file"},
    ProblemType{"unsupported-content-encoding", 415, "Unsupported content encoding"},
    ProblemType{"unsupported-media-type", 415, "Unsupported media type"},
    ProblemType{"uri-too-long", 414, "URI too long"},
    ProblemType{"usage", 400, "Bad command line"},
};

}  // namespace

std::span<const ProblemType> problem_types() { return kProblemTypes; }

const ProblemType* find_problem_type(std::string_view slug) {
  const auto it = std::lower_bound(kProblemTypes.begin(), kProblemTypes.end(), slug,
                                   [](const ProblemType& t, std::string_view s) { return t.slug < s; });
  return it != kProblemTypes.end() && it->slug == slug ? &*it : nullptr;
}

Problem make_problem(std::string_view slug, std::string detail, std::string pointer) {
  const ProblemType* type = find_problem_type(slug);
  if (type == nullptr) {
    return Problem{500, problem_type("internal"), "Internal error",
                   "problem type '" + std::string(slug) + "' is not in the problem table: " + detail, std::move(pointer)};
  }
  return Problem{type->status, problem_type(type->slug), std::string(type->title), std::move(detail), std::move(pointer)};
}

void throw_problem(std::string_view slug, std::string detail, std::string pointer) {
  throw ProblemError(make_problem(slug, std::move(detail), std::move(pointer)));
}

}  // namespace aeroresp::api
