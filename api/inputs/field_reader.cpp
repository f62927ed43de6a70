#include "api/inputs/field_reader.hpp"

#include <cmath>

#include "api/validation/problem_types.hpp"

namespace aeroresp::api {
namespace {

using nlohmann::json;

double finite_number(const json& v, const std::string& pointer, std::string_view what) {
  if (!v.is_number()) invalid_value(pointer, std::string(what) + " must be a number, not " + std::string(v.type_name()));
  const double d = v.get<double>();
  if (!std::isfinite(d)) invalid_value(pointer, std::string(what) + " must be a finite number");
  return d;
}

std::int64_t bounded_integer(const json& v, const std::string& pointer, std::string_view what, std::int64_t min,
                             std::int64_t max) {
  const std::string range = " in " + std::to_string(min) + ".." + std::to_string(max);
  if (v.is_number_unsigned()) {
    // Beyond INT64_MAX an unsigned is above every max this reader takes.
    const std::uint64_t u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(max)) invalid_value(pointer, std::string(what) + " must be an integer" + range);
    return static_cast<std::int64_t>(u);
  }
  if (v.is_number_integer()) {
    const std::int64_t i = v.get<std::int64_t>();
    if (i < min || i > max) invalid_value(pointer, std::string(what) + " must be an integer" + range);
    return i;
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    // 2^63 is exactly representable; every double below it in magnitude converts exactly.
    if (std::isfinite(d) && std::floor(d) == d && d >= -9223372036854775808.0 && d < 9223372036854775808.0) {
      const auto i = static_cast<std::int64_t>(d);
      if (i >= min && i <= max) return i;
    }
  }
  invalid_value(pointer, std::string(what) + " must be an integer" + range);
}

}  // namespace

std::string quoted(std::string_view key) {
  std::string out(1, '\'');
  out += key;
  out += '\'';
  return out;
}

void invalid_value(std::string pointer, std::string detail) {
  throw_problem("invalid-value", std::move(detail), std::move(pointer));
}

void require_positive(double value, const std::string& pointer, const std::string& what) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    invalid_value(pointer, what + " must be positive (got " + std::to_string(value) + ")");
  }
}

void rethrow_parameter_error(const ParameterError& e, const std::string& prefix) {
  invalid_value(prefix + e.path(), e.what());
}

std::string FieldReader::at(std::string_view key) const { return append_json_pointer(pointer_, key); }
std::string FieldReader::at(std::size_t index) const { return append_json_pointer(pointer_, std::to_string(index)); }

bool FieldReader::has(std::string_view key) const {
  return value_->is_object() && value_->contains(std::string(key));
}

const json& FieldReader::member(std::string_view key) const {
  if (!value_->is_object()) invalid_value(pointer_, "expected an object");
  const auto it = value_->find(std::string(key));
  if (it == value_->end()) invalid_value(at(key), "required field " + quoted(key) + " is missing");
  return *it;
}

FieldReader FieldReader::object(std::string_view key) const { return FieldReader(member(key), at(key)); }

FieldReader FieldReader::element(std::size_t index) const {
  if (!value_->is_array() || index >= value_->size()) invalid_value(at(index), "no element " + std::to_string(index));
  return FieldReader((*value_)[index], at(index));
}

double FieldReader::number(std::string_view key) const {
  const json& v = member(key);
  // The pointer and the message are built only for a value that is refused.
  if (v.is_number()) {
    const double d = v.get<double>();
    if (std::isfinite(d)) return d;
  }
  return finite_number(v, at(key), quoted(key));
}

double FieldReader::number_or(std::string_view key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

std::int64_t FieldReader::integer(std::string_view key, std::int64_t min, std::int64_t max) const {
  return bounded_integer(member(key), at(key), quoted(key), min, max);
}

std::int64_t FieldReader::integer_or(std::string_view key, std::int64_t fallback, std::int64_t min,
                                     std::int64_t max) const {
  return has(key) ? integer(key, min, max) : fallback;
}

std::string FieldReader::text(std::string_view key) const {
  const json& v = member(key);
  if (!v.is_string()) invalid_value(at(key), quoted(key) + " must be a string");
  return v.get<std::string>();
}

std::string FieldReader::text_or(std::string_view key, std::string fallback) const {
  return has(key) ? text(key) : std::move(fallback);
}

bool FieldReader::flag_or(std::string_view key, bool fallback) const {
  if (!has(key)) return fallback;
  const json& v = member(key);
  if (!v.is_boolean()) invalid_value(at(key), quoted(key) + " must be true or false");
  return v.get<bool>();
}

std::vector<double> FieldReader::numbers(std::string_view key) const {
  const FieldReader list = object(key);
  if (!list.value().is_array()) invalid_value(list.pointer(), quoted(key) + " must be an array of numbers");
  std::vector<double> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    // A catalog vehicle holds thousands of numbers: the element's pointer only for a refusal.
    const json& v = list.value()[i];
    if (v.is_number()) {
      const double d = v.get<double>();
      if (std::isfinite(d)) {
        out.push_back(d);
        continue;
      }
    }
    out.push_back(list.element(i).as_number());
  }
  return out;
}

double FieldReader::as_number() const { return finite_number(*value_, pointer_, "the value"); }

}  // namespace aeroresp::api
