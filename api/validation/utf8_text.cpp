#include "api/validation/utf8_text.hpp"

#include <algorithm>

namespace aeroresp::api {
namespace {

// Length of the well-formed UTF-8 sequence starting at text[at], 0 if there is none there.
// The byte ranges are those of the Unicode Standard, Table 3-7 (Well-Formed UTF-8 Byte
// Sequences), which is RFC 3629's grammar.
std::size_t sequence_length(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char second_low = 0x80, second_high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) second_low = 0xA0;   // no overlong 3-byte forms
    if (lead == 0xED) second_high = 0x9F;  // no UTF-16 surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) second_low = 0x90;   // no overlong 4-byte forms
    if (lead == 0xF4) second_high = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;  // 80..C1 (continuation or overlong lead), F5..FF
  }
  if (text.size() - at < length) return 0;
  if (byte(at + 1) < second_low || byte(at + 1) > second_high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(at + k) < 0x80 || byte(at + k) > 0xBF) return 0;
  }
  return length;
}

void append_hex_escape(std::string& out, unsigned char byte) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  out += "\\x";
  out += kHex[byte >> 4];
  out += kHex[byte & 0x0F];
}

std::string sanitize(std::string_view text, std::size_t max_bytes, bool escape_controls) {
  std::string out;
  out.reserve(std::min(text.size(), max_bytes) + 3);
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t length = sequence_length(text, at);
    const unsigned char lead = static_cast<unsigned char>(text[at]);
    const bool escaped = length == 0 || (escape_controls && length == 1 && (lead < 0x20 || lead == 0x7F));
    const std::size_t produced = escaped ? 4 : length;
    if (out.size() + produced > max_bytes) {
      out += "...";
      return out;
    }
    if (escaped) {
      append_hex_escape(out, lead);
      at += 1;
    } else {
      out.append(text.substr(at, length));
      at += length;
    }
  }
  return out;
}

}  // namespace

std::size_t valid_utf8_prefix(std::string_view text) {
  std::size_t at = 0;
  while (at < text.size()) {
    // ASCII runs are the common case: skip them a byte at a time without the table.
    if (static_cast<unsigned char>(text[at]) < 0x80) {
      ++at;
      continue;
    }
    const std::size_t length = sequence_length(text, at);
    if (length == 0) return at;
    at += length;
  }
  return at;
}

std::string echo_text(std::string_view text, std::size_t max_bytes) { return sanitize(text, max_bytes, true); }

std::string truncate_utf8(std::string_view text, std::size_t max_bytes) { return sanitize(text, max_bytes, false); }

}  // namespace aeroresp::api
