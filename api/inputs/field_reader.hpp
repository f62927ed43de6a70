#pragma once
// The one way the api reads a field of a job document: every read knows the JSON pointer of the
// field it reads, so every bad value becomes a 422 "invalid-value" problem that names it. The
// schemas check types and simple ranges first; these readers check what a schema cannot (finite
// values, integers that fit, sizes that fit in memory) and never let a value wrap or truncate
// (2^53 read as int, 2^64-1 read as -1).
//
//   const FieldReader job(document);              // pointer ""
//   const double dt = job.number("dt_s");          // "/dt_s" when missing or not finite
//   const auto every = job.integer_or("output_every", 1, 1);   // 1..INT64_MAX
//   const FieldReader ts = job.object("model").object("typical_section");
//   ts.pointer() == "/model/typical_section"
//
// Core ParameterErrors (core/parameter_error.hpp) become the same problem through
// rethrow_parameter_error, the parameter's path appended to the pointer of the object the
// parameters came from.

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/parameter_error.hpp"

namespace aeroresp::api {

// 'key' for a message (built by appending: GCC 12 warns falsely on "'" + std::string(...), bug 105329).
std::string quoted(std::string_view key);

// 422 "invalid-value" at `pointer`: the one signature (pointer first, like the problem it makes).
[[noreturn]] void invalid_value(std::string pointer, std::string detail);

// 422 "invalid-value" at `pointer` unless `value` is finite and greater than zero; `what` names the
// value in the detail.
void require_positive(double value, const std::string& pointer, const std::string& what);

// 422 "invalid-value" at `prefix` + e.path(), the core's message as the detail.
[[noreturn]] void rethrow_parameter_error(const ParameterError& e, const std::string& prefix);

// Runs `build()`; a ParameterError it throws becomes the problem at `prefix` + its path.
template <typename Build>
auto with_parameter_pointer(const std::string& prefix, Build&& build) -> decltype(build()) {
  try {
    return build();
  } catch (const ParameterError& e) {
    rethrow_parameter_error(e, prefix);
  }
}

class FieldReader {
 public:
  explicit FieldReader(const nlohmann::json& value, std::string pointer = "")
      : value_(&value), pointer_(std::move(pointer)) {}

  const nlohmann::json& value() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  // The pointer of member `key` (RFC 6901 escaping), or of element `index`.
  std::string at(std::string_view key) const;
  std::string at(std::size_t index) const;

  bool has(std::string_view key) const;
  // Member `key`; 422 "required field ... is missing" when absent.
  const nlohmann::json& member(std::string_view key) const;
  // Member `key` (an object or an array) as a reader of its own.
  FieldReader object(std::string_view key) const;
  FieldReader element(std::size_t index) const;
  std::size_t size() const { return value_->size(); }

  // A finite number (1e999 and NaN cannot come from JSON text, but can from a document built in
  // code; an integer is read exactly as the double nearest to it).
  double number(std::string_view key) const;
  double number_or(std::string_view key, double fallback) const;
  // An integral number in [min, max] (an integral float such as 3.0 too); out of range is a 422,
  // never a wrap or a truncation.
  std::int64_t integer(std::string_view key, std::int64_t min = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t max = std::numeric_limits<std::int64_t>::max()) const;
  std::int64_t integer_or(std::string_view key, std::int64_t fallback,
                          std::int64_t min = std::numeric_limits<std::int64_t>::min(),
                          std::int64_t max = std::numeric_limits<std::int64_t>::max()) const;
  std::string text(std::string_view key) const;
  std::string text_or(std::string_view key, std::string fallback) const;
  bool flag_or(std::string_view key, bool fallback) const;
  // An array of finite numbers; an element that is not one is reported at its own pointer.
  std::vector<double> numbers(std::string_view key) const;

  // This value itself (for elements of arrays): a finite number.
  double as_number() const;

 private:
  const nlohmann::json* value_;
  std::string pointer_;
};

}  // namespace aeroresp::api
