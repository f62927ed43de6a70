#pragma once
// A stored result parsed with its long arrays of numbers left where they are: the document
// holds everything else, each long array stays empty in it and is read again from the text,
// in pieces, when a figure or a table asks for it. A figure of a large result then holds the
// series it draws, a CSV table a small buffer per column, never the whole result
// (docs/reliability.md, "Memory of the server process").
//
// The figures and tables are written from a nlohmann::json document, so the arrays are found
// where they read them: plots::numbers() and csv::doubles() give a left-out array's numbers,
// csv::write_history() and csv::ColumnReader stream its elements and whole_array() gives one to
// code that counts or indexes it, while a PresentedResult scope says which result this thread
// is presenting. Code that read a left-out array any other way would see it empty:
// tests/api/outputs/deferred_result_test.cpp draws every figure and writes every table of every
// example with every array of numbers left out and compares them byte for byte.

#include <cstddef>
#include <functional>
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
};

// Reads the elements of a left-out array one at a time, as nlohmann's parser would give them
// (integers as integers, other numbers as doubles, null), through a buffer of its own.
class DeferredArrayCursor {
 public:
  DeferredArrayCursor(const ResultBytes& bytes, std::size_t text_size, const DeferredArray& array,
                      std::size_t buffer_bytes);
  std::size_t size() const noexcept { return count_; }
  // The next element; null past the end.
  nlohmann::json next();

 private:
  bool fill();
  const ResultBytes* bytes_;
  std::size_t text_size_, offset_, count_, read_ = 0;
  std::string buffer_;
  std::size_t position_ = 0, length_ = 0;
};

class DeferredResult {
 public:
  // Parses the text (its `size` bytes read through `bytes`, kResultParsePiece at a time): every
  // array of numbers and nulls only, with at least `min_deferred` elements, is left out (empty in
  // document()); 0 leaves none out. Throws std::runtime_error when the text cannot be read or is
  // not JSON. `bytes` is kept for reading the left-out arrays later.
  static std::shared_ptr<DeferredResult> parse(ResultBytes bytes, std::size_t size, std::size_t min_deferred);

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
