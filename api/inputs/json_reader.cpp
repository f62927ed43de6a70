#include "api/inputs/json_reader.hpp"

#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "api/validation/problem.hpp"
#include "api/validation/problem_types.hpp"
#include "api/validation/utf8_text.hpp"

namespace aeroresp::api {
namespace {

using json = nlohmann::json;

struct Failure {
  std::string slug, detail, pointer;  // slug: a type of the problem table
};

// nlohmann's DOM builder behind a SAX front that counts values and depth and keeps the path
// to the current value, so a limit stops the parse (a SAX event returning false ends it) and
// names where it was crossed.
class LimitedDomBuilder {
 public:
  LimitedDomBuilder(json& root, const JsonReadLimits& limits) : dom_(root, false), limits_(limits) {}

  bool null() { return begin_value() && dom_.null(); }
  bool boolean(bool value) { return begin_value() && dom_.boolean(value); }
  bool number_integer(json::number_integer_t value) { return begin_value() && dom_.number_integer(value); }
  bool number_unsigned(json::number_unsigned_t value) { return begin_value() && dom_.number_unsigned(value); }
  bool number_float(json::number_float_t value, const json::string_t& text) {
    return begin_value() && dom_.number_float(value, text);
  }
  bool string(json::string_t& value) { return begin_value() && dom_.string(value); }
  bool binary(json::binary_t& value) { return begin_value() && dom_.binary(value); }

  bool start_object(std::size_t size) { return begin_container(false) && dom_.start_object(size); }
  bool key(json::string_t& name) {
    Frame& frame = frames_.back();
    frame.key = name.substr(0, kMaxProblemPointerBytes);
    // RFC 8259 §4 leaves duplicate names to the reader; last-wins would hide what the sender
    // meant (a second "vehicle" silently replacing the first), so a repeated name is refused.
    if (!frame.keys.insert(name).second) {
      failure_ = Failure{"duplicate-key", "the object has the key '" + echo_text(name, 80) +
                             "' more than once; each key may appear once",
                         pointer()};
      return false;
    }
    return dom_.key(name);
  }
  bool end_object() {
    frames_.pop_back();
    return dom_.end_object();
  }
  bool start_array(std::size_t size) { return begin_container(true) && dom_.start_array(size); }
  bool end_array() {
    frames_.pop_back();
    return dom_.end_array();
  }

  bool parse_error(std::size_t position, const std::string& last_token, const json::exception& error) {
    std::string detail;
    if (error.id == 406) {
      detail = "a JSON number at byte " + std::to_string(position) + " is beyond the range of a double";
    } else {
      detail = "JSON syntax error at byte " + std::to_string(position);
      if (!last_token.empty()) detail += " near '" + echo_text(last_token, 40) + "'";
    }
    failure_ = Failure{"malformed-json", std::move(detail), ""};
    return false;
  }

  const std::optional<Failure>& failure() const { return failure_; }

 private:
  struct Frame {
    bool is_array = false;
    std::size_t elements = 0;  // array: values started so far
    std::string key;           // object: the key of the current member
    std::unordered_set<std::string> keys;  // object: the keys read so far
  };

  bool begin_value() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().elements;
    if (++values_ > limits_.max_values) {
      failure_ = Failure{"json-too-many-values", "the JSON text has more than " + std::to_string(limits_.max_values) +
                             " values (arrays, objects, numbers, strings ...); this is the first one beyond",
                         pointer()};
      return false;
    }
    return true;
  }

  bool begin_container(bool is_array) {
    if (!begin_value()) return false;
    if (frames_.size() >= limits_.max_depth) {
      failure_ = Failure{"json-too-deep", "arrays and objects nest more than " + std::to_string(limits_.max_depth) +
                             " levels deep; this one is the first beyond",
                         pointer()};
      return false;
    }
    frames_.push_back(Frame{is_array, 0, {}});
    return true;
  }

  // The JSON pointer of the value being read.
  std::string pointer() const {
    std::string result;
    for (const Frame& frame : frames_) {
      if (result.size() > kMaxProblemPointerBytes) break;  // Problem::to_json cuts it anyway
      result = append_json_pointer(result, frame.is_array ? std::to_string(frame.elements - 1) : frame.key);
    }
    return result;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const JsonReadLimits& limits_;
  std::vector<Frame> frames_;
  std::size_t values_ = 0;
  std::optional<Failure> failure_;
};

}  // namespace

json read_json(std::string_view text, const JsonReadLimits& limits) {
  const std::size_t valid = valid_utf8_prefix(text);
  if (valid != text.size()) {
    throw_problem("malformed-json", "the text is not valid UTF-8 at byte " + std::to_string(valid + 1));
  }
  json root;
  LimitedDomBuilder builder(root, limits);
  const bool ok = json::sax_parse(text.begin(), text.end(), &builder, json::input_format_t::json, true, false);
  if (!ok || builder.failure()) {
    if (const std::optional<Failure>& f = builder.failure()) throw_problem(f->slug, f->detail, f->pointer);
    throw_problem("malformed-json", "the JSON text could not be read");
  }
  return root;
}

}  // namespace aeroresp::api
