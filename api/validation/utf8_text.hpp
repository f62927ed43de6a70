#pragma once
// UTF-8 checks and the one way client-supplied text is echoed back: in problem
// details, in log lines, in any message built from bytes a client sent. JSON output can only
// hold valid UTF-8, and a reply should not grow with the size of a hostile name.

#include <cstddef>
#include <string>
#include <string_view>

namespace aeroresp::api {

// Echoed names, ids and values are cut to this many bytes (then "..." is appended).
inline constexpr std::size_t kMaxEchoBytes = 80;

// The length of the longest prefix of `text` that is well-formed UTF-8 (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF); text.size() when all of it is.
std::size_t valid_utf8_prefix(std::string_view text);

inline bool is_valid_utf8(std::string_view text) { return valid_utf8_prefix(text) == text.size(); }

// `text` made safe to show: every byte that is not part of a well-formed UTF-8 sequence, and
// every control character (U+0000..U+001F, U+007F), becomes "\xHH"; the result is cut at a
// character boundary to at most max_bytes (plus "..." when something was cut). Always valid
// UTF-8 without control characters, so it can go in JSON, a header or a log line.
std::string echo_text(std::string_view text, std::size_t max_bytes = kMaxEchoBytes);

// `text` cut to at most max_bytes at a character boundary ("..." appended when cut); invalid
// UTF-8 becomes "\xHH" but control characters are kept (a JSON encoder escapes them).
std::string truncate_utf8(std::string_view text, std::size_t max_bytes);

}  // namespace aeroresp::api
