#include "server/http/stored_result_document.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <utility>
#include <vector>

namespace aeroresp::server {
namespace {

using json = nlohmann::json;

// The reader's bytes, one piece in memory at a time.
class StoredResultPieces {
 public:
  explicit StoredResultPieces(ResultReader& reader) : reader_(reader), buffer_(kStoredResultPiece, '\0') { fill(); }

  bool at_end() const noexcept { return position_ == length_; }
  char current() const noexcept { return buffer_[position_]; }
  void advance() {
    if (++position_ == length_) fill();
  }

 private:
  void fill() {
    position_ = 0;
    length_ = std::min(buffer_.size(), reader_.size() - offset_);
    if (length_ > 0 && !reader_.read(offset_, buffer_.data(), length_)) {
      throw std::runtime_error("the stored result could not be read at byte " + std::to_string(offset_));
    }
    offset_ += length_;
  }

  ResultReader& reader_;
  std::string buffer_;
  std::size_t offset_ = 0, position_ = 0, length_ = 0;
};

// An input iterator over the pieces, for nlohmann's iterator input adapter; the default one is
// the end.
class StoredResultIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  StoredResultIterator() = default;
  explicit StoredResultIterator(StoredResultPieces* pieces) : pieces_(pieces) {}

  char operator*() const noexcept { return pieces_->current(); }
  StoredResultIterator& operator++() {
    pieces_->advance();
    return *this;
  }
  bool operator==(const StoredResultIterator& other) const noexcept { return done() == other.done(); }
  bool operator!=(const StoredResultIterator& other) const noexcept { return !(*this == other); }

 private:
  bool done() const noexcept { return pieces_ == nullptr || pieces_->at_end(); }
  StoredResultPieces* pieces_ = nullptr;
};

// Builds the document as nlohmann's own DOM parser does (the last of duplicate keys wins), but
// gives every array back its spare capacity when it ends: a history of 10^5 samples grown by
// doubling would otherwise hold up to twice its size.
class CompactDocumentBuilder {
 public:
  explicit CompactDocumentBuilder(json& root) : root_(root) {}

  bool null() { return put(nullptr) != nullptr; }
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
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& error) {
    throw std::runtime_error("the stored result is not JSON at byte " + std::to_string(position) + ": " + error.what());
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

std::shared_ptr<const json> parse_stored_result(const JobStore& store, const std::string& id) {
  const std::unique_ptr<ResultReader> reader = store.open_result(id);
  if (!reader) return nullptr;
  StoredResultPieces pieces(*reader);
  auto document = std::make_shared<json>();
  CompactDocumentBuilder builder(*document);
  json::sax_parse(StoredResultIterator(&pieces), StoredResultIterator(), &builder);
  return document;
}

}  // namespace aeroresp::server
