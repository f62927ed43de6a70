#include "api/outputs/deferred_result.hpp"

#include <algorithm>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace aeroresp::api {
namespace {

using json = nlohmann::json;

thread_local const DeferredResult* t_presented = nullptr;

// The text's bytes, one piece in memory at a time.
class ResultTextPieces {
 public:
  ResultTextPieces(const ResultBytes& bytes, std::size_t size)
      : bytes_(bytes), size_(size), buffer_(std::min(size, kResultParsePiece), '\0') {
    fill();
  }

  bool at_end() const noexcept { return position_ == length_; }
  char current() const noexcept { return buffer_[position_]; }
  void advance() {
    if (++position_ == length_) fill();
  }
  // The bytes the parser has taken so far.
  std::size_t consumed() const noexcept { return offset_ - length_ + position_; }
  // The bytes from `offset` to the end of the piece in memory (none when it is not there).
  std::string_view buffered_from(std::size_t offset) const noexcept {
    const std::size_t start = offset_ - length_;
    if (offset < start || offset >= offset_) return {};
    return std::string_view(buffer_.data() + (offset - start), offset_ - offset);
  }
  // Goes on from byte `offset` (not before consumed()): the bytes skipped are not read.
  void skip_to(std::size_t offset) {
    const std::size_t start = offset_ - length_;
    if (offset < offset_) {
      position_ = offset - start;
      return;
    }
    offset_ = offset;
    fill();
  }

 private:
  void fill() {
    position_ = 0;
    length_ = std::min(buffer_.size(), size_ - offset_);
    if (length_ > 0 && !bytes_(offset_, buffer_.data(), length_)) {
      throw std::runtime_error("the stored result could not be read at byte " + std::to_string(offset_));
    }
    offset_ += length_;
  }

  const ResultBytes& bytes_;
  std::size_t size_;
  std::string buffer_;
  std::size_t offset_ = 0, position_ = 0, length_ = 0;
};

// An input iterator over the pieces, for nlohmann's iterator input adapter (which takes one
// character at a time, so consumed() is where the parser is); the default one is the end.
class ResultTextIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  ResultTextIterator() = default;
  explicit ResultTextIterator(ResultTextPieces* pieces) : pieces_(pieces) {}

  char operator*() const noexcept { return pieces_->current(); }
  ResultTextIterator& operator++() {
    pieces_->advance();
    return *this;
  }
  bool operator==(const ResultTextIterator& other) const noexcept { return done() == other.done(); }
  bool operator!=(const ResultTextIterator& other) const noexcept { return !(*this == other); }

 private:
  bool done() const noexcept { return pieces_ == nullptr || pieces_->at_end(); }
  ResultTextPieces* pieces_ = nullptr;
};

bool is_json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// An array found by a scan of its characters: the offset of its ']' and its element count.
struct NumberArrayExtent {
  std::size_t close = 0;
  std::size_t count = 0;
};

// What a scan of an array's characters makes of one character: go on, the array's ']' (the
// extent is complete), or a character the array may not hold.
enum class ScanStep { more, closed, refused };

// Feeds the stored text from `from` on to `step(c)`, one character at a time, the parse's
// buffered piece first and then 64 KiB reads, until it answers closed (the array's extent: the
// offset of that ']' and `count`) or refused, or the text ends (nothing).
template <class Step>
std::optional<NumberArrayExtent> scan_array_text(const ResultTextPieces& pieces, const ResultBytes& bytes,
                                                 std::size_t size, std::size_t from, const std::size_t& count,
                                                 Step&& step) {
  std::string spill;
  std::size_t offset = from;
  std::string_view chunk = pieces.buffered_from(offset);
  for (;;) {
    if (chunk.empty()) {
      if (offset >= size) return std::nullopt;
      spill.resize(std::min(std::size_t{64} << 10, size - offset));
      if (!bytes(offset, spill.data(), spill.size())) {
        throw std::runtime_error("the stored result could not be read at byte " + std::to_string(offset));
      }
      chunk = spill;
    }
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      const ScanStep answer = step(chunk[i]);
      if (answer == ScanStep::closed) return NumberArrayExtent{offset + i, count};
      if (answer == ScanStep::refused) return std::nullopt;
    }
    offset += chunk.size();
    chunk = {};
  }
}

// Where an array of numbers and nulls only ends (the offset of its ']') and how many elements
// it has, scanned from `after_open` (just after its '['): the piece in memory first, then the
// store. Nothing for an array holding anything else (a string, an object, an array, true or
// false) or a text that ends first; nlohmann's parser then reads it as any other. The scan only
// tells the characters of numbers from the rest: the elements are read as numbers (and checked)
// when a figure or a table reads the array back.
std::optional<NumberArrayExtent> scan_number_array(const ResultTextPieces& pieces, const ResultBytes& bytes,
                                                   std::size_t size, std::size_t after_open) {
  std::size_t count = 0;
  bool in_element = false;
  return scan_array_text(pieces, bytes, size, after_open, count, [&](char c) {
    if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E' || c == 'n' || c == 'u' ||
        c == 'l') {
      if (!in_element) ++count;
      in_element = true;
      return ScanStep::more;
    }
    if (c == ',' || is_json_space(c)) {
      in_element = false;
      return ScanStep::more;
    }
    return c == ']' ? ScanStep::closed : ScanStep::refused;
  });
}

// Where an array of objects ends (the offset of its ']') and how many elements it has from
// `from` on (a point between two of its elements, or just after its '['), scanned as
// scan_number_array does: only strings, braces and brackets are told apart, so that the
// elements are found, not read; nothing when an element is anything but an object or the text
// ends first. The elements are parsed (and checked) when a figure or a table reads them.
std::optional<NumberArrayExtent> scan_object_array(const ResultTextPieces& pieces, const ResultBytes& bytes,
                                                   std::size_t size, std::size_t from) {
  std::size_t count = 0, depth = 0;
  bool in_string = false, escaped = false;
  return scan_array_text(pieces, bytes, size, from, count, [&](char c) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (depth > 0) {
      if (c == '"') in_string = true;
      else if (c == '{' || c == '[') ++depth;
      else if (c == '}' || c == ']') --depth;
    } else if (c == '{') {
      ++count;
      depth = 1;
    } else if (c == ']') {
      return ScanStep::closed;
    } else if (c != ',' && !is_json_space(c)) {
      return ScanStep::refused;
    }
    return ScanStep::more;
  });
}

// One step from a container to a member: a key of an object or an index of an array.
struct PathStep {
  bool is_index = false;
  std::size_t index = 0;
  std::string key;
};

// Builds the document as nlohmann's own DOM parser does (the last of duplicate keys wins), but
// gives every array back its spare capacity when it ends (a history of 10^5 samples grown by
// doubling would otherwise hold up to twice its size) and leaves out the long arrays of numbers:
// an array of numbers and nulls with at least min_deferred elements is found by a scan of its
// characters and skipped, its elements never lexed (nor read from the store) by the parser; an
// array the scan does not take (it ends early, or is not numbers only) is parsed, and once its
// numbers and nulls reach min_deferred they are dropped and only counted; should anything else
// follow, they are read back from the text. An array whose elements are objects is parsed
// until it holds min_objects of them; then they are dropped (with any arrays left out inside
// them) and the rest of the array is found by a scan of its characters and skipped, unless the
// scan meets an element that is not an object: the array is then parsed whole, as any other.
class DeferringDocumentBuilder {
 public:
  DeferringDocumentBuilder(json& root, ResultTextPieces& pieces, const ResultBytes& bytes, std::size_t size,
                           std::size_t min_deferred, std::size_t min_objects)
      : root_(root), pieces_(pieces), bytes_(bytes), size_(size), min_deferred_(min_deferred),
        min_objects_(min_objects) {}

  bool null() { return scalar(nullptr, true); }
  bool boolean(bool value) { return scalar(value, false); }
  bool number_integer(json::number_integer_t value) { return scalar(value, true); }
  bool number_unsigned(json::number_unsigned_t value) { return scalar(value, true); }
  bool number_float(json::number_float_t value, const json::string_t&) { return scalar(value, true); }
  bool string(json::string_t& value) { return scalar(std::move(value), false); }
  bool binary(json::binary_t& value) { return scalar(json::binary(std::move(value)), false); }
  bool start_object(std::size_t) {
    open(json::object(), 0);
    return true;
  }
  bool key(json::string_t& name) {
    key_ = std::move(name);
    member_ = &(*open_.back().node)[key_];
    return true;
  }
  bool end_object() {
    close();
    // The parser has taken the element's '}' and nothing after it.
    if (!open_.empty() && open_.back().mode == Mode::objects && ++open_.back().count == min_objects_) {
      Open& array = open_.back();
      const std::optional<NumberArrayExtent> rest = scan_object_array(pieces_, bytes_, size_, pieces_.consumed());
      if (rest) {
        json::array_t().swap(array.node->get_ref<json::array_t&>());
        deferred_.resize(array.deferred_before);
        array.mode = Mode::skipped_objects;
        array.count += rest->count;
        pieces_.skip_to(rest->close);
      } else {
        array.mode = Mode::mixed;
      }
    }
    return true;
  }
  bool start_array(std::size_t) {
    // The parser has taken the '[' and nothing after it: it reads the ']' next when the array
    // is skipped.
    const std::size_t begin = pieces_.consumed() - 1;
    open(json::array(), begin);
    Open& array = open_.back();
    if (array.mode == Mode::scalars && min_deferred_ > 0) {
      const std::optional<NumberArrayExtent> extent = scan_number_array(pieces_, bytes_, size_, begin + 1);
      if (extent && extent->count >= min_deferred_) {
        array.mode = Mode::counting;
        array.count = extent->count;
        pieces_.skip_to(extent->close);
      }
    }
    return true;
  }
  bool end_array() {
    Open& array = open_.back();
    if (array.mode == Mode::counting || array.mode == Mode::skipped_objects) {
      deferred_.push_back({path_, DeferredArray{array.begin, array.count, array.mode == Mode::skipped_objects}});
    } else {
      array.node->get_ref<json::array_t&>().shrink_to_fit();
    }
    close();
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& error) {
    throw std::runtime_error("the stored result is not JSON at byte " + std::to_string(position) + ": " + error.what());
  }

  // The left-out arrays, by the path from the root to each.
  std::vector<std::pair<std::vector<PathStep>, DeferredArray>> deferred_;

 private:
  // An open array holds numbers and nulls only so far (scalars; also while empty), has dropped
  // them (counting), holds objects only so far (objects), has dropped them and skipped the rest
  // (skipped_objects), or holds something else (mixed); objects are mixed.
  enum class Mode { scalars, counting, objects, skipped_objects, mixed };
  struct Open {
    json* node;
    Mode mode;
    std::size_t begin;
    std::size_t count;
    std::size_t deferred_before;  // deferred_.size() when it opened
  };

  bool scalar(json value, bool number_or_null) {
    if (!open_.empty() && open_.back().node->is_array()) {
      Open& array = open_.back();
      if (number_or_null && (array.mode == Mode::scalars || array.mode == Mode::counting) && min_deferred_ > 0) {
        if (array.mode == Mode::counting) {
          ++array.count;
          return true;
        }
        array.node->get_ref<json::array_t&>().push_back(std::move(value));
        if (++array.count == min_deferred_) {
          json::array_t().swap(array.node->get_ref<json::array_t&>());
          array.mode = Mode::counting;
        }
        return true;
      }
      mix(array);
    }
    put(std::move(value));
    return true;
  }

  // Anything but a number or null in an array: it is kept whole after all, its dropped elements
  // read back from the text.
  void mix(Open& array) {
    if (array.mode == Mode::counting) {
      DeferredArrayCursor cursor(bytes_, size_, DeferredArray{array.begin, array.count}, std::size_t{64} << 10);
      json::array_t& elements = array.node->get_ref<json::array_t&>();
      elements.reserve(array.count);
      for (std::size_t k = 0; k < array.count; ++k) elements.push_back(cursor.next());
    }
    array.mode = Mode::mixed;
  }

  void open(json container, std::size_t begin) {
    if (!open_.empty() && open_.back().node->is_array()) {
      Open& parent = open_.back();
      if (container.is_object() && min_objects_ > 0 &&
          ((parent.mode == Mode::scalars && parent.node->empty()) || parent.mode == Mode::objects)) {
        parent.mode = Mode::objects;
      } else {
        mix(parent);
      }
    }
    PathStep step;
    if (!open_.empty()) {
      json& parent = *open_.back().node;
      step.is_index = parent.is_array();
      if (step.is_index) step.index = parent.size();
      else step.key = key_;
    }
    const bool is_array = container.is_array();
    json* node = put(std::move(container));
    if (!open_.empty()) path_.push_back(std::move(step));
    open_.push_back({node, is_array && (min_deferred_ > 0 || min_objects_ > 0) ? Mode::scalars : Mode::mixed, begin, 0,
                     deferred_.size()});
  }

  void close() {
    open_.pop_back();
    if (!open_.empty()) path_.pop_back();
  }

  json* put(json value) {
    if (open_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    json& parent = *open_.back().node;
    if (parent.is_array()) {
      parent.get_ref<json::array_t&>().push_back(std::move(value));
      return &parent.get_ref<json::array_t&>().back();
    }
    *member_ = std::move(value);
    return member_;
  }

  json& root_;
  ResultTextPieces& pieces_;
  const ResultBytes& bytes_;
  std::size_t size_, min_deferred_, min_objects_;
  std::vector<Open> open_;
  std::vector<PathStep> path_;  // to open_.back() from the root
  std::string key_;
  json* member_ = nullptr;
};

// One number or null of a left-out array (`length` characters, NUL-terminated) as nlohmann's
// lexer reads it: an integer without a fraction or exponent (signed when negative, unsigned
// otherwise) unless it overflows, else a double. nlohmann converts with strtod (in the C
// locale's terms: it puts the locale's decimal point in first); from_chars gives the same
// correctly rounded double, faster, and strtod is asked only where from_chars gives up (a
// value beyond the doubles' range).
json element_value(char* token, std::size_t length) {
  const char* const end = token + length;
  if (length == 4 && std::memcmp(token, "null", 4) == 0) return json();
  if (std::find_if(token, token + length, [](char c) { return c == '.' || c == 'e' || c == 'E'; }) == end) {
    if (token[0] == '-') {
      json::number_integer_t value = 0;
      const auto [at, ec] = std::from_chars(token, end, value);
      if (ec == std::errc() && at == end) return json(value);
    } else {
      json::number_unsigned_t value = 0;
      const auto [at, ec] = std::from_chars(token, end, value);
      if (ec == std::errc() && at == end) return json(value);
    }
  }
  double value = 0.0;
  const auto [at, ec] = std::from_chars(token, end, value);
  if (ec == std::errc() && at == end) return json(value);
  const char decimal_point = *std::localeconv()->decimal_point;
  if (decimal_point != '.') std::replace(token, token + length, '.', decimal_point);
  char* stop = nullptr;
  value = std::strtod(token, &stop);
  if (stop != end) {
    throw std::runtime_error("the stored result has an array element '" + std::string(token, length) +
                             "' that is not a number");
  }
  return json(value);
}

// Builds one element of a left-out array of objects as nlohmann's DOM parser does (the last of
// duplicate keys wins), its arrays given back their spare capacity when they end.
class ElementBuilder {
 public:
  explicit ElementBuilder(json& root) : root_(root) {}

  bool null() { return put(json()) != nullptr; }
  bool boolean(bool value) { return put(value) != nullptr; }
  bool number_integer(json::number_integer_t value) { return put(value) != nullptr; }
  bool number_unsigned(json::number_unsigned_t value) { return put(value) != nullptr; }
  bool number_float(json::number_float_t value, const json::string_t&) { return put(value) != nullptr; }
  bool string(json::string_t& value) { return put(std::move(value)) != nullptr; }
  bool binary(json::binary_t& value) { return put(json::binary(std::move(value))) != nullptr; }
  bool start_object(std::size_t) {
    open_.push_back(put(json::object()));
    return true;
  }
  bool key(json::string_t& name) {
    member_ = &(*open_.back())[name];
    return true;
  }
  bool end_object() {
    open_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    open_.push_back(put(json::array()));
    return true;
  }
  bool end_array() {
    open_.back()->get_ref<json::array_t&>().shrink_to_fit();
    open_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& error) {
    throw std::runtime_error(std::string("a stored result's array has an element that is not JSON: ") + error.what());
  }

 private:
  json* put(json value) {
    if (open_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    json& parent = *open_.back();
    if (parent.is_array()) {
      parent.get_ref<json::array_t&>().push_back(std::move(value));
      return &parent.get_ref<json::array_t&>().back();
    }
    *member_ = std::move(value);
    return member_;
  }

  json& root_;
  std::vector<json*> open_;
  json* member_ = nullptr;
};

}  // namespace

// The cursor's bytes from where it is, refilled as the parser takes them; the default one is
// the end (as is a cursor at the end of the text).
class DeferredArrayCursor::Chars {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  Chars() = default;
  explicit Chars(DeferredArrayCursor* cursor) : cursor_(cursor) {}

  char operator*() const noexcept { return cursor_->buffer_[cursor_->position_]; }
  Chars& operator++() {
    if (++cursor_->position_ == cursor_->length_) cursor_->fill();
    return *this;
  }
  bool operator==(const Chars& other) const noexcept { return done() == other.done(); }
  bool operator!=(const Chars& other) const noexcept { return !(*this == other); }

 private:
  bool done() const noexcept { return cursor_ == nullptr || cursor_->position_ == cursor_->length_; }
  DeferredArrayCursor* cursor_ = nullptr;
};

DeferredArrayCursor::DeferredArrayCursor(const ResultBytes& bytes, std::size_t text_size, const DeferredArray& array,
                                         std::size_t buffer_bytes)
    : bytes_(&bytes), text_size_(text_size), offset_(array.begin), count_(array.count),
      buffer_(std::max<std::size_t>(buffer_bytes, 64), '\0') {
  if (!fill() || buffer_[0] != '[') throw std::runtime_error("a stored result's array is not where it was parsed");
  position_ = 1;
}

bool DeferredArrayCursor::fill() {
  position_ = 0;
  length_ = std::min(buffer_.size(), text_size_ - std::min(offset_, text_size_));
  if (length_ == 0) return false;
  if (!(*bytes_)(offset_, buffer_.data(), length_)) {
    throw std::runtime_error("the stored result could not be read at byte " + std::to_string(offset_));
  }
  offset_ += length_;
  return true;
}

json DeferredArrayCursor::next() {
  if (read_ == count_) return json();
  // To the element's first character.
  for (;;) {
    if (position_ == length_ && !fill()) {
      throw std::runtime_error("a stored result's array ends before its counted elements");
    }
    const char c = buffer_[position_];
    if (c != ',' && !is_json_space(c)) break;
    ++position_;
  }
  const char first = buffer_[position_];
  if (first != '{' && first != '[' && first != '"' && first != 't' && first != 'f') return next_number();
  // An object (or any value but a number) is parsed where it is: nlohmann's parser takes its
  // characters one at a time and stops at its last, the buffer refilled under it as it goes.
  json element;
  ElementBuilder builder(element);
  json::sax_parse(Chars(this), Chars(), &builder, nlohmann::json::input_format_t::json, false);
  ++read_;
  return element;
}

json DeferredArrayCursor::next_number() {
  char token[80];
  std::size_t length = 0;
  for (;;) {
    if (position_ == length_ && !fill()) break;
    const char c = buffer_[position_];
    if (c == ',' || c == ']' || is_json_space(c)) {
      if (length > 0) break;
      if (c == ']') break;
      ++position_;
      continue;
    }
    if (length + 1 == sizeof token) throw std::runtime_error("a stored result's array has an element too long for a number");
    token[length++] = c;
    ++position_;
  }
  if (length == 0) throw std::runtime_error("a stored result's array ends before its counted elements");
  token[length] = '\0';
  ++read_;
  return element_value(token, length);
}

std::shared_ptr<DeferredResult> DeferredResult::parse(ResultBytes bytes, std::size_t size, std::size_t min_deferred,
                                                      std::size_t min_deferred_objects) {
  std::shared_ptr<DeferredResult> result(new DeferredResult());
  result->bytes_ = std::move(bytes);
  result->size_ = size;
  ResultTextPieces pieces(result->bytes_, size);
  DeferringDocumentBuilder builder(result->document_, pieces, result->bytes_, size, min_deferred,
                                   min_deferred_objects);
  json::sax_parse(ResultTextIterator(&pieces), ResultTextIterator(), &builder);
  // Addresses are final only now (arrays moved as they grew and shrank).
  for (const auto& [path, array] : builder.deferred_) {
    const json* node = &result->document_;
    for (const PathStep& step : path) {
      if (step.is_index) {
        node = node->is_array() && step.index < node->size() ? &(*node)[step.index] : nullptr;
      } else {
        const auto it = node->is_object() ? node->find(step.key) : node->end();
        node = node->is_object() && it != node->end() ? &*it : nullptr;
      }
      if (node == nullptr) break;
    }
    // A duplicate key may have replaced the array (the last wins): then it is not left out.
    if (node != nullptr && node->is_array() && node->empty()) result->deferred_[node] = array;
  }
  if (result->deferred_.empty()) result->bytes_ = nullptr;  // nothing to read again
  return result;
}

const DeferredArray* DeferredResult::deferred(const json& array) const {
  if (deferred_.empty()) return nullptr;
  const auto it = deferred_.find(&array);
  return it == deferred_.end() ? nullptr : &it->second;
}

std::vector<double> DeferredResult::doubles(const DeferredArray& array) const {
  DeferredArrayCursor cursor(bytes_, size_, array, kResultParsePiece);
  std::vector<double> out;
  out.reserve(array.count);
  for (std::size_t k = 0; k < array.count; ++k) {
    const json v = cursor.next();
    out.push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

json DeferredResult::elements(const DeferredArray& array) const {
  DeferredArrayCursor cursor(bytes_, size_, array, kResultParsePiece);
  json::array_t out;
  out.reserve(array.count);
  for (std::size_t k = 0; k < array.count; ++k) out.push_back(cursor.next());
  return json(std::move(out));
}

DeferredArrayCursor DeferredResult::cursor(const DeferredArray& array, std::size_t buffer_bytes) const {
  return DeferredArrayCursor(bytes_, size_, array, buffer_bytes);
}

const DeferredResult* presented_result() noexcept { return t_presented; }

const json& whole_array(const json& array, json& storage) {
  const DeferredArray* deferred = presented_deferred(array);
  if (deferred == nullptr) return array;
  storage = presented_result()->elements(*deferred);
  return storage;
}

std::size_t element_count(const json& array) {
  if (!array.is_array()) return 0;
  const DeferredArray* deferred = presented_deferred(array);
  return deferred == nullptr ? array.size() : deferred->count;
}

ElementRange::ElementRange(const json& array, std::size_t buffer_bytes) : array_(&array) {
  if (const DeferredArray* deferred = presented_deferred(array)) {
    cursor_.emplace(presented_result()->cursor(*deferred, buffer_bytes));
    count_ = deferred->count;
  } else {
    count_ = array.is_array() ? array.size() : 0;
  }
}

ElementRange::iterator ElementRange::begin() {
  iterator it;
  it.range_ = this;
  if (cursor_) {
    if (count_ > 0) current_ = cursor_->next();
  } else {
    it.it_ = array_->cbegin();
  }
  return it;
}

ElementRange::iterator ElementRange::end() {
  iterator it;
  it.range_ = this;
  if (cursor_) it.index_ = count_;
  else it.it_ = array_->cend();
  return it;
}

ElementRange::iterator& ElementRange::iterator::operator++() {
  if (range_->cursor_) {
    if (++index_ < range_->count_) range_->current_ = range_->cursor_->next();
    else range_->current_ = json();
  } else {
    ++it_;
  }
  return *this;
}

const json& kept_element(const json& array, const json& element, json& storage) {
  if (presented_deferred(array) == nullptr) return element;
  storage = element;
  return storage;
}

const json& first_element(const json& array, json& storage) {
  static const json kNull;
  if (!array.is_array()) return kNull;
  if (const DeferredArray* deferred = presented_deferred(array)) {
    if (deferred->count == 0) return kNull;
    storage = presented_result()->cursor(*deferred, kElementBuffer).next();
    return storage;
  }
  return array.empty() ? kNull : array.front();
}

PresentedResult::PresentedResult(const DeferredResult& result) noexcept : previous_(t_presented) {
  t_presented = &result;
}

PresentedResult::~PresentedResult() { t_presented = previous_; }

}  // namespace aeroresp::api
