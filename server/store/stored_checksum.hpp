#pragma once
// The checksum stored beside every stored result and cache entry and checked on every read, so a
// damaged or truncated byte string is never served as if it were what was written (a bit flip
// on disk, a torn write, a file edited by hand). Not a defence against an attacker who can write
// the database: a fast 64-bit hash of the bytes and their length, 8 bytes per step, written as
// 16 hex digits. Incremental, so a result streamed in pieces is checked without holding it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace aeroresp::server {

class StoredChecksum {
 public:
  void update(std::string_view bytes);
  // 16 lowercase hex digits.
  std::string hex() const;

 private:
  void mix(std::uint64_t word);
  std::uint64_t state_ = 0x9e3779b97f4a7c15ull;
  std::uint64_t length_ = 0;
  unsigned char tail_[8] = {};
  std::size_t tail_size_ = 0;
};

// The checksum of one byte string.
std::string stored_checksum(std::string_view bytes);

class ResultReader;

// Throw ResultCorrupt (server/store/job_store.hpp) naming the job when the stored result's bytes do
// not match `expected`; the reader's version reads it through in pieces first.
void verify_stored_result(const std::string& job_id, std::string_view text, const std::string& expected);
void verify_result_reader(const std::string& job_id, ResultReader& reader, const std::string& expected);

}  // namespace aeroresp::server
