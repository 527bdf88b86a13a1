#include "core/perception/clip/utf8.h"

#include <gtest/gtest.h>

namespace vlpg {
namespace {

TEST(Utf8Test, RoundTripsEveryEncodingLength) {
  const std::u32string text = U"a\u00e9\u65e5\U0001F600";
  EXPECT_EQ(encode_utf8(text), "a\xc3\xa9\xe6\x97\xa5\xf0\x9f\x98\x80");
  EXPECT_EQ(decode_utf8(encode_utf8(text)), text);
}

TEST(Utf8Test, ReplacesEachMalformedByte) {
  EXPECT_EQ(decode_utf8("\x80"), U"\uFFFD");                      // Stray continuation byte.
  EXPECT_EQ(decode_utf8("a\xe6\x97"), U"a\uFFFD\uFFFD");          // Truncated sequence.
  EXPECT_EQ(decode_utf8("\xc0\xaf"), U"\uFFFD\uFFFD");            // Overlong '/'.
  EXPECT_EQ(decode_utf8("\xed\xa0\x80"), U"\uFFFD\uFFFD\uFFFD");  // Encoded surrogate.
  EXPECT_EQ(decode_utf8("\xf4\x90\x80\x80x"), U"\uFFFD\uFFFD\uFFFD\uFFFDx");  // > U+10FFFF.
}

}  // namespace
}  // namespace vlpg
