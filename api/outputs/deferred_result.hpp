#pragma once
// A stored result parsed with its long arrays of numbers and its long arrays of objects left
// where they are: the document holds everything else, each long array stays empty in it and is
// read again from the text, in pieces, when a figure or a table asks for it. A figure of a large
// result then holds the series it draws, a CSV table a small buffer per column or one row at a
// time, never the whole result (docs/reliability.md, "Memory of the server process").
//
// The figures and tables are written from a nlohmann::json document, so the arrays are found
// where they read them: plots::numbers() and csv::doubles() give a left-out array's numbers,
// csv::write_history() and csv::ColumnReader stream its elements, elements_of() gives the
// elements of any array one at a time (an array of objects left out: each parsed from the text
// as it is reached, through a bounded buffer), element_count() its length, and whole_array()
// gives one whole to code that indexes it, while a PresentedResult scope says which result this
// thread is presenting. Code that read a left-out array any other way would see it empty:
// tests/api/outputs/deferred_result_test.cpp draws every figure and writes every table of every
// example with every array of numbers, and then every array of objects too, left out and
// compares them byte for byte.

#include <cstddef>
#include <functional>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

namespace aeroresp::api {

// Bytes [offset, offset + n) of a result's text into out; false on a read error.
using ResultBytes = std::function<bool(std::size_t offset, char* out, std::size_t n)>;

// The bytes read from a result's text at a time while it is parsed.
inline constexpr std::size_t kResultParsePiece = std::size_t{256} << 10;

// Where a left-out array is in the text, and how many elements it has.
struct DeferredArray {
  std::size_t begin = 0;  // the offset of its '['
  std::size_t count = 0;
  bool objects = false;  // its elements are objects (else numbers and nulls)
};

// The buffer an array of objects is read through, one element at a time, by elements_of().
inline constexpr std::size_t kElementBuffer = std::size_t{64} << 10;

// Reads the elements of a left-out array one at a time, as nlohmann's parser would give them
// (integers as integers, other numbers as doubles, null; an object parsed whole, its own arrays
// in it), through a buffer of its own: an element longer than the buffer is parsed as the
// buffer is refilled, never held as text.
class DeferredArrayCursor {
 public:
  DeferredArrayCursor(const ResultBytes& bytes, std::size_t text_size, const DeferredArray& array,
                      std::size_t buffer_bytes);
  std::size_t size() const noexcept { return count_; }
  // The next element; null past the end.
  nlohmann::json next();

  // The cursor's bytes as an input iterator for nlohmann's parser (one character at a time).
  class Chars;

 private:
  bool fill();
  nlohmann::json next_number();
  const ResultBytes* bytes_;
  std::size_t text_size_, offset_, count_, read_ = 0;
  std::string buffer_;
  std::size_t position_ = 0, length_ = 0;
};

class DeferredResult {
 public:
  // Parses the text (its `size` bytes read through `bytes`, kResultParsePiece at a time): every
  // array of numbers and nulls only, with at least `min_deferred` elements, and every array of
  // objects only, with at least `min_deferred_objects`, is left out (empty in document()); 0
  // leaves none out. An array of objects is parsed until it has `min_deferred_objects` (so
  // those are in memory at once, briefly), then its elements are dropped and the rest of it is
  // skipped by a scan of its characters (strings, brackets and braces), never parsed; nested in
  // an element that is read back, a long array is in that element whole. Throws
  // std::runtime_error when the text cannot be read or is not JSON. `bytes` is kept for reading
  // the left-out arrays later.
  static std::shared_ptr<DeferredResult> parse(ResultBytes bytes, std::size_t size, std::size_t min_deferred,
                                               std::size_t min_deferred_objects = 0);

  const nlohmann::json& document() const noexcept { return document_; }
  // The left-out array `array` is (by identity: an element of document()), or nothing.
  const DeferredArray* deferred(const nlohmann::json& array) const;
  std::size_t deferred_count() const noexcept { return deferred_.size(); }
  // Its numbers; NaN for null.
  std::vector<double> doubles(const DeferredArray& array) const;
  // Its elements as the JSON array the whole document would hold.
  nlohmann::json elements(const DeferredArray& array) const;
  DeferredArrayCursor cursor(const DeferredArray& array, std::size_t buffer_bytes) const;

 private:
  DeferredResult() = default;
  ResultBytes bytes_;
  std::size_t size_ = 0;
  nlohmann::json document_;
  std::unordered_map<const nlohmann::json*, DeferredArray> deferred_;
};

// The result this thread presents (figures and tables read its left-out arrays); null outside a
// PresentedResult scope.
const DeferredResult* presented_result() noexcept;

// The left-out array `array` is in the presented result, or nothing (also for any array of a
// result without left-out arrays).
inline const DeferredArray* presented_deferred(const nlohmann::json& array) {
  if (!array.is_array() || !array.empty()) return nullptr;
  const DeferredResult* result = presented_result();
  return result == nullptr ? nullptr : result->deferred(array);
}

// `array` itself, or, when it is a left-out array of the presented result, its elements read
// into `storage` (for code that reads an array other than through plots::numbers(),
// csv::doubles() or csv::write_history()).
const nlohmann::json& whole_array(const nlohmann::json& array, nlohmann::json& storage);

// The number of elements of `array` (of a left-out array of the presented result too); 0 for
// anything but an array.
std::size_t element_count(const nlohmann::json& array);

// The elements of `array`, for one pass of a range-for: the document's own (anything but an
// array iterates as nlohmann does: an object its values, a scalar itself, null nothing), or,
// for a left-out array of the presented result, each read from the text as the loop reaches it
// (a reference to an element lasts until the loop goes on; copy what must outlive it).
class ElementRange {
 public:
  explicit ElementRange(const nlohmann::json& array, std::size_t buffer_bytes = kElementBuffer);

  class iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = nlohmann::json;
    using difference_type = std::ptrdiff_t;
    using pointer = const nlohmann::json*;
    using reference = const nlohmann::json&;
    const nlohmann::json& operator*() const { return range_->cursor_ ? range_->current_ : *it_; }
    const nlohmann::json* operator->() const { return &**this; }
    iterator& operator++();
    bool operator==(const iterator& other) const {
      return range_->cursor_ ? index_ == other.index_ : it_ == other.it_;
    }
    bool operator!=(const iterator& other) const { return !(*this == other); }

   private:
    friend class ElementRange;
    ElementRange* range_ = nullptr;
    std::size_t index_ = 0;
    nlohmann::json::const_iterator it_;
  };

  // Once only for a left-out array (its elements are read as the loop goes).
  iterator begin();
  iterator end();
  std::size_t size() const noexcept { return count_; }

 private:
  const nlohmann::json* array_;
  std::optional<DeferredArrayCursor> cursor_;
  nlohmann::json current_;
  std::size_t count_ = 0;
};

inline ElementRange elements_of(const nlohmann::json& array, std::size_t buffer_bytes = kElementBuffer) {
  return ElementRange(array, buffer_bytes);
}

// `element`, reached by a loop over elements_of(array), as a reference that outlives the loop:
// itself for an array of the document, else copied into `storage`.
const nlohmann::json& kept_element(const nlohmann::json& array, const nlohmann::json& element, nlohmann::json& storage);

// The first element of `array` (read into `storage` when it is left out), or null.
const nlohmann::json& first_element(const nlohmann::json& array, nlohmann::json& storage);

class PresentedResult {
 public:
  explicit PresentedResult(const DeferredResult& result) noexcept;
  ~PresentedResult();
  PresentedResult(const PresentedResult&) = delete;
  PresentedResult& operator=(const PresentedResult&) = delete;

 private:
  const DeferredResult* previous_;
};

}  // namespace aeroresp::api
