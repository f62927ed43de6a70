#include "server/store/stored_checksum.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include "server/store/job_store.hpp"

namespace aeroresp::server {

void StoredChecksum::mix(std::uint64_t word) {
  // Multiply-xorshift steps (as in splitmix64): every input bit reaches every state bit.
  state_ ^= word + 0x9e3779b97f4a7c15ull;
  state_ *= 0xbf58476d1ce4e5b9ull;
  state_ ^= state_ >> 31;
  state_ *= 0x94d049bb133111ebull;
  state_ ^= state_ >> 29;
}

void StoredChecksum::update(std::string_view bytes) {
  length_ += bytes.size();
  std::size_t at = 0;
  if (tail_size_ > 0) {
    while (tail_size_ < 8 && at < bytes.size()) tail_[tail_size_++] = static_cast<unsigned char>(bytes[at++]);
    if (tail_size_ < 8) return;
    std::uint64_t word;
    std::memcpy(&word, tail_, 8);
    mix(word);
    tail_size_ = 0;
  }
  for (; at + 8 <= bytes.size(); at += 8) {
    std::uint64_t word;
    std::memcpy(&word, bytes.data() + at, 8);
    mix(word);
  }
  while (at < bytes.size()) tail_[tail_size_++] = static_cast<unsigned char>(bytes[at++]);
}

std::string StoredChecksum::hex() const {
  StoredChecksum last = *this;
  std::uint64_t word = 0;
  std::memcpy(&word, last.tail_, last.tail_size_);
  last.mix(word);
  last.mix(length_);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(last.state_));
  return text;
}

std::string stored_checksum(std::string_view bytes) {
  StoredChecksum sum;
  sum.update(bytes);
  return sum.hex();
}

namespace {

[[noreturn]] void throw_result_corrupt(const std::string& job_id) {
  throw ResultCorrupt("the stored result of job '" + job_id +
                      "' does not match the checksum written with it (damaged on disk): it is not served");
}

}  // namespace

void verify_stored_result(const std::string& job_id, std::string_view text, const std::string& expected) {
  if (stored_checksum(text) != expected) throw_result_corrupt(job_id);
}

void verify_result_reader(const std::string& job_id, ResultReader& reader, const std::string& expected) {
  StoredChecksum sum;
  std::vector<char> piece(std::size_t{1} << 20);
  for (std::size_t offset = 0; offset < reader.size();) {
    const std::size_t n = std::min(piece.size(), reader.size() - offset);
    if (!reader.read(offset, piece.data(), n)) throw_result_corrupt(job_id);
    sum.update(std::string_view(piece.data(), n));
    offset += n;
  }
  if (sum.hex() != expected) throw_result_corrupt(job_id);
}

}  // namespace aeroresp::server
