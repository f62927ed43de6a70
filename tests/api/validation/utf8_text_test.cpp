// api/utf8_text: the UTF-8 grammar of RFC 3629 (Unicode Table 3-7) and the echo of client text.

#include "api/validation/utf8_text.hpp"

#include <string>

#include <gtest/gtest.h>

namespace aeroresp::api {
namespace {

TEST(Utf8Text, AcceptsEveryWellFormedLength) {
  EXPECT_TRUE(is_valid_utf8(""));
  EXPECT_TRUE(is_valid_utf8("plain ascii"));
  EXPECT_TRUE(is_valid_utf8("\xC3\xA9"));          // é, 2 bytes
  EXPECT_TRUE(is_valid_utf8("\xE2\x82\xAC"));      // €, 3 bytes
  EXPECT_TRUE(is_valid_utf8("\xF0\x9F\x9A\x80"));  // rocket, 4 bytes
  EXPECT_TRUE(is_valid_utf8("\xF4\x8F\xBF\xBF"));  // U+10FFFF, the last code point
  EXPECT_TRUE(is_valid_utf8(std::string("a\0b", 3)));
}

TEST(Utf8Text, RefusesWhatRfc3629Forbids) {
  EXPECT_FALSE(is_valid_utf8("\xFF"));              // the issue's %ff
  EXPECT_FALSE(is_valid_utf8("\xC3\x28"));          // the issue's %c3%28: lead byte, no continuation
  EXPECT_FALSE(is_valid_utf8("\xC0\x80"));          // overlong NUL
  EXPECT_FALSE(is_valid_utf8("\xE0\x80\xAF"));      // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xED\xA0\x80"));      // UTF-16 surrogate U+D800
  EXPECT_FALSE(is_valid_utf8("\xF4\x90\x80\x80"));  // U+110000
  EXPECT_FALSE(is_valid_utf8("\xE2\x82"));          // cut short
  EXPECT_FALSE(is_valid_utf8("\x80"));              // a lone continuation byte
}

TEST(Utf8Text, ValidPrefixStopsAtTheFirstBadByte) {
  EXPECT_EQ(valid_utf8_prefix("abc\xFF" "def"), 3u);
  EXPECT_EQ(valid_utf8_prefix("\xC3\xA9\xC3"), 2u);
  EXPECT_EQ(valid_utf8_prefix("abc"), 3u);
}

TEST(Utf8Text, EchoShowsBadBytesAndControlsAsHex) {
  EXPECT_EQ(echo_text("a\xFF" "b"), "a\\xFFb");
  EXPECT_EQ(echo_text("line\r\nX-Injected: 1"), "line\\x0D\\x0AX-Injected: 1");
  EXPECT_EQ(echo_text("caf\xC3\xA9"), "caf\xC3\xA9");
  EXPECT_TRUE(is_valid_utf8(echo_text("\xC3\x28\xED\xA0\x80")));
}

TEST(Utf8Text, EchoIsBoundedAndCutsAtACharacterBoundary) {
  const std::string huge(1 << 20, 'k');
  const std::string echoed = echo_text(huge);
  EXPECT_EQ(echoed.size(), kMaxEchoBytes + 3);
  EXPECT_EQ(echoed.substr(echoed.size() - 3), "...");
  // 3-byte characters never split: 5 bytes of room take one euro sign.
  EXPECT_EQ(echo_text("\xE2\x82\xAC\xE2\x82\xAC", 5), "\xE2\x82\xAC...");
  EXPECT_EQ(echo_text("short", 5), "short");
}

TEST(Utf8Text, TruncateKeepsControlsForTheJsonEncoder) {
  EXPECT_EQ(truncate_utf8("a\nb", 10), "a\nb");
  EXPECT_EQ(truncate_utf8("a\xFF", 10), "a\\xFF");
  EXPECT_EQ(truncate_utf8("abcdef", 3), "abc...");
}

}  // namespace
}  // namespace aeroresp::api
