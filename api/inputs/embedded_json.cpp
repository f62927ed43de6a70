#include "api/inputs/embedded_json.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

namespace aeroresp::api {
namespace {

using json = nlohmann::json;

class EmbeddedJsonReader {
 public:
  explicit EmbeddedJsonReader(std::string_view text) : at_(text.data()), end_(text.data() + text.size()), begin_(at_) {}

  json document() {
    json value = read_value(0);
    skip_space();
    if (at_ != end_) fail("text after the document");
    return value;
  }

 private:
  static constexpr int kMaxDepth = 512;

  [[noreturn]] void fail(const char* what) const {
    throw std::invalid_argument("embedded JSON: " + std::string(what) + " at byte " +
                                std::to_string(at_ - begin_ + 1));
  }

  void skip_space() {
    while (at_ != end_ && (*at_ == ' ' || *at_ == '\n' || *at_ == '\r' || *at_ == '\t')) ++at_;
  }

  bool literal(std::string_view word) {
    if (static_cast<std::size_t>(end_ - at_) < word.size() || std::memcmp(at_, word.data(), word.size()) != 0) return false;
    at_ += word.size();
    return true;
  }

  json read_value(int depth) {
    if (depth > kMaxDepth) fail("nesting too deep");
    skip_space();
    if (at_ == end_) fail("end of text where a value belongs");
    switch (*at_) {
      case '{': return read_object(depth);
      case '[': return read_array(depth);
      case '"': return json(read_string());
      case 't': if (literal("true")) return json(true); break;
      case 'f': if (literal("false")) return json(false); break;
      case 'n': if (literal("null")) return json(nullptr); break;
      default: return read_number();
    }
    fail("not a value");
  }

  json read_object(int depth) {
    ++at_;  // '{'
    json value(json::value_t::object);
    auto& members = value.get_ref<json::object_t&>();
    skip_space();
    if (at_ != end_ && *at_ == '}') {
      ++at_;
      return value;
    }
    for (;;) {
      skip_space();
      if (at_ == end_ || *at_ != '"') fail("expected a member's name");
      std::string name = read_string();
      skip_space();
      if (at_ == end_ || *at_ != ':') fail("expected ':'");
      ++at_;
      members[std::move(name)] = read_value(depth + 1);  // a repeated name keeps its last value, as json::parse
      skip_space();
      if (at_ == end_) fail("unterminated object");
      if (*at_ == ',') {
        ++at_;
        continue;
      }
      if (*at_ != '}') fail("expected ',' or '}'");
      ++at_;
      return value;
    }
  }

  json read_array(int depth) {
    ++at_;  // '['
    json value(json::value_t::array);
    auto& elements = value.get_ref<json::array_t&>();
    skip_space();
    if (at_ != end_ && *at_ == ']') {
      ++at_;
      return value;
    }
    for (;;) {
      elements.push_back(read_value(depth + 1));
      skip_space();
      if (at_ == end_) fail("unterminated array");
      if (*at_ == ',') {
        ++at_;
        continue;
      }
      if (*at_ != ']') fail("expected ',' or ']'");
      ++at_;
      return value;
    }
  }

  unsigned hex4() {
    if (end_ - at_ < 4) fail("short \\u escape");
    unsigned code = 0;
    for (int i = 0; i < 4; ++i, ++at_) {
      const char c = *at_;
      code <<= 4;
      if (c >= '0' && c <= '9') code |= static_cast<unsigned>(c - '0');
      else if (c >= 'a' && c <= 'f') code |= static_cast<unsigned>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') code |= static_cast<unsigned>(c - 'A' + 10);
      else fail("bad \\u escape");
    }
    return code;
  }

  static void append_utf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  std::string read_string() {
    ++at_;  // '"'
    std::string out;
    for (;;) {
      const char* run = at_;
      while (at_ != end_ && *at_ != '"' && *at_ != '\\') ++at_;
      out.append(run, static_cast<std::size_t>(at_ - run));
      if (at_ == end_) fail("unterminated string");
      if (*at_ == '"') {
        ++at_;
        return out;
      }
      ++at_;  // '\\'
      if (at_ == end_) fail("unterminated escape");
      const char c = *at_++;
      switch (c) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned code = hex4();
          if (code >= 0xD800 && code <= 0xDBFF) {  // a surrogate pair's first half
            if (end_ - at_ < 6 || at_[0] != '\\' || at_[1] != 'u') fail("lone surrogate");
            at_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) fail("bad surrogate pair");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code <= 0xDFFF) {
            fail("lone surrogate");
          }
          append_utf8(out, code);
          break;
        }
        default: fail("bad escape");
      }
    }
  }

  // As nlohmann's lexer: an integer (no fraction, no exponent) is unsigned, or signed when it
  // has a minus sign, and a double when it does not fit; anything else is a double.
  json read_number() {
    const char* start = at_;
    const char* p = at_;
    if (p != end_ && *p == '-') ++p;
    if (p == end_ || *p < '0' || *p > '9') fail("not a value");
    if (*p == '0') {
      ++p;
    } else {
      while (p != end_ && *p >= '0' && *p <= '9') ++p;
    }
    bool integral = true;
    if (p != end_ && *p == '.') {
      integral = false;
      ++p;
      if (p == end_ || *p < '0' || *p > '9') fail("bad number");
      while (p != end_ && *p >= '0' && *p <= '9') ++p;
    }
    if (p != end_ && (*p == 'e' || *p == 'E')) {
      integral = false;
      ++p;
      if (p != end_ && (*p == '+' || *p == '-')) ++p;
      if (p == end_ || *p < '0' || *p > '9') fail("bad number");
      while (p != end_ && *p >= '0' && *p <= '9') ++p;
    }
    at_ = p;
    if (integral) {
      if (*start == '-') {
        std::int64_t value = 0;
        const auto [end, error] = std::from_chars(start, p, value);
        if (error == std::errc() && end == p) return json(static_cast<json::number_integer_t>(value));
      } else {
        std::uint64_t value = 0;
        const auto [end, error] = std::from_chars(start, p, value);
        if (error == std::errc() && end == p) return json(static_cast<json::number_unsigned_t>(value));
      }
    }
    double value = 0.0;
    const auto [end, error] = std::from_chars(start, p, value);
    if (error != std::errc() || end != p) fail("number out of range");
    return json(value);
  }

  const char* at_;
  const char* end_;
  const char* begin_;
};

// The bytes a skim stops at: quotes and brackets inside a value, quotes and backslashes in a
// string, the ends of a scalar; everything else (digits above all) is stepped over by one
// table lookup.
constexpr std::array<bool, 256> byte_table(std::string_view stops) {
  std::array<bool, 256> t{};
  for (const char c : stops) t[static_cast<unsigned char>(c)] = true;
  return t;
}
constexpr std::array<bool, 256> kInValue = byte_table("\"{}[]");
constexpr std::array<bool, 256> kInString = byte_table("\"\\");
constexpr std::array<bool, 256> kAfterScalar = byte_table(",}] \n\r\t");

// Steps over values by their brackets and quotes alone: nothing is converted or stored.
class EmbeddedJsonSkimmer {
 public:
  explicit EmbeddedJsonSkimmer(std::string_view text) : at_(text.data()), end_(text.data() + text.size()), begin_(at_) {}

  // Every member, or (with `wanted`) the members up to the first of that name. With
  // `elements_of`, the elements of the first member of that name that is an array are read in
  // the same pass into `elements`.
  std::vector<EmbeddedMember> members(std::optional<std::string_view> wanted = std::nullopt,
                                      std::optional<std::string_view> elements_of = std::nullopt,
                                      std::vector<std::string_view>* elements = nullptr) {
    std::vector<EmbeddedMember> out;
    open('{');
    if (close('}')) {
      finish();
      return out;
    }
    bool elements_read = false;
    for (;;) {
      skip_space();
      if (at_ == end_ || *at_ != '"') fail("expected a member's name");
      const char* name = at_ + 1;
      skip_string();
      const std::string_view name_text(name, static_cast<std::size_t>(at_ - 1 - name));
      skip_space();
      if (at_ == end_ || *at_ != ':') fail("expected ':'");
      ++at_;
      skip_space();
      if (!elements_read && elements_of && name_text == *elements_of && at_ != end_ && *at_ == '[') {
        const char* start = at_;
        *elements = array_here();
        out.push_back({name_text, std::string_view(start, static_cast<std::size_t>(at_ - start))});
        elements_read = true;
      } else {
        out.push_back({name_text, value()});
      }
      if (wanted && name_text == *wanted) return out;
      if (!next('}')) {
        finish();
        return out;
      }
    }
  }

  std::vector<std::string_view> elements() {
    std::vector<std::string_view> out = array_here();
    finish();
    return out;
  }

 private:
  // The elements of the array at the cursor, which then stands just past it.
  std::vector<std::string_view> array_here() {
    std::vector<std::string_view> out;
    open('[');
    if (close(']')) return out;
    for (;;) {
      out.push_back(value());
      if (!next(']')) return out;
    }
  }
  [[noreturn]] void fail(const char* what) const {
    throw std::invalid_argument("embedded JSON: " + std::string(what) + " at byte " + std::to_string(at_ - begin_ + 1));
  }
  void skip_space() {
    while (at_ != end_ && (*at_ == ' ' || *at_ == '\n' || *at_ == '\r' || *at_ == '\t')) ++at_;
  }
  void open(char bracket) {
    skip_space();
    if (at_ == end_ || *at_ != bracket) fail(bracket == '{' ? "not an object" : "not an array");
    ++at_;
  }
  bool close(char bracket) {
    skip_space();
    if (at_ == end_ || *at_ != bracket) return false;
    ++at_;
    return true;
  }
  // After a member or an element: true at ',' (another follows), false at the closing bracket.
  bool next(char bracket) {
    skip_space();
    if (at_ != end_ && *at_ == ',') {
      ++at_;
      return true;
    }
    if (at_ == end_ || *at_ != bracket) fail(bracket == '}' ? "expected ',' or '}'" : "expected ',' or ']'");
    ++at_;
    return false;
  }
  void finish() {  // nothing but spaces after the document
    skip_space();
    if (at_ != end_) fail("text after the document");
  }
  void skip_string() {  // at the opening quote, to just past the closing one
    for (++at_; at_ != end_; ++at_) {
      while (at_ != end_ && !kInString[static_cast<unsigned char>(*at_)]) ++at_;
      if (at_ == end_) break;
      if (*at_ == '"') {
        ++at_;
        return;
      }
      if (++at_ == end_) break;  // the escaped byte
    }
    fail("unterminated string");
  }
  std::string_view value() {
    skip_space();
    const char* start = at_;
    if (at_ == end_) fail("end of text where a value belongs");
    if (*at_ == '"') {
      skip_string();
    } else if (*at_ == '{' || *at_ == '[') {
      int depth = 0;
      while (at_ != end_) {
        while (at_ != end_ && !kInValue[static_cast<unsigned char>(*at_)]) ++at_;
        if (at_ == end_) break;
        const char c = *at_;
        if (c == '"') {
          skip_string();
          continue;
        }
        ++at_;
        if (c == '{' || c == '[') {
          ++depth;
        } else if (--depth == 0) {
          break;
        }
      }
      if (depth != 0) fail("unterminated value");
    } else {
      while (at_ != end_ && !kAfterScalar[static_cast<unsigned char>(*at_)]) ++at_;
    }
    if (at_ == start) fail("end of text where a value belongs");
    return {start, static_cast<std::size_t>(at_ - start)};
  }

  const char* at_;
  const char* end_;
  const char* begin_;
};

}  // namespace

json read_embedded_json(std::string_view text) { return EmbeddedJsonReader(text).document(); }

std::vector<EmbeddedMember> embedded_object_members(std::string_view object_text) {
  return EmbeddedJsonSkimmer(object_text).members();
}

std::optional<std::string_view> embedded_object_member(std::string_view object_text, std::string_view name) {
  const std::vector<EmbeddedMember> members = EmbeddedJsonSkimmer(object_text).members(name);
  if (members.empty() || members.back().name != name) return std::nullopt;
  return members.back().value;
}

std::vector<EmbeddedMember> embedded_object_members(std::string_view object_text, std::string_view array_name,
                                                    std::vector<std::string_view>& elements) {
  elements.clear();
  return EmbeddedJsonSkimmer(object_text).members(std::nullopt, array_name, &elements);
}

std::vector<std::string_view> embedded_array_elements(std::string_view array_text) {
  return EmbeddedJsonSkimmer(array_text).elements();
}

}  // namespace aeroresp::api
