#include "api/validation/problem.hpp"

#include <utility>

#include "api/validation/utf8_text.hpp"

namespace aeroresp::api {
namespace {

// what() carries the whole problem so that a ProblemError logged as a plain exception still
// says which field was wrong.
std::string describe(const Problem& p) {
  std::string text = truncate_utf8(p.title, kMaxProblemDetailBytes);
  if (!p.detail.empty()) text += ": " + truncate_utf8(p.detail, kMaxProblemDetailBytes);
  if (!p.pointer.empty()) text += " (at " + truncate_utf8(p.pointer, kMaxProblemPointerBytes) + ")";
  return text;
}

}  // namespace

nlohmann::json Problem::to_json() const {
  nlohmann::json j = {{"type", truncate_utf8(type, kMaxProblemDetailBytes)},
                      {"title", truncate_utf8(title, kMaxProblemDetailBytes)},
                      {"status", status},
                      {"detail", truncate_utf8(detail, kMaxProblemDetailBytes)}};
  if (!pointer.empty()) j["pointer"] = truncate_utf8(pointer, kMaxProblemPointerBytes);
  return j;
}

std::string problem_type(std::string_view slug) {
  std::string type(kProblemTypePrefix);
  type += slug;
  return type;
}

ProblemError::ProblemError(Problem p) : std::runtime_error(describe(p)), problem_(std::move(p)) {}

std::string append_json_pointer(std::string_view pointer, std::string_view token) {
  std::string result(pointer);
  result += '/';
  for (const char c : token) {
    if (c == '~') {
      result += "~0";
    } else if (c == '/') {
      result += "~1";
    } else {
      result += c;
    }
  }
  return result;
}

}  // namespace aeroresp::api
