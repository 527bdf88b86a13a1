#include "core/perception/clip/unicode_class.h"

#include <gtest/gtest.h>

namespace vlpg {
namespace {

// Expected values are Python 3.11's unicodedata.category() / str.isspace() / str.lower().
TEST(UnicodeClassTest, ClassifiesLettersAsCategoryL) {
  for (const char32_t c : {U'a', U'Z', U'\u00e9', U'\u00aa', U'\u03a3', U'\u0416', U'\u65e5',
                           U'\u306e', U'\u30fc', U'\uac00', U'\U00020000'}) {
    EXPECT_TRUE(is_unicode_letter(c)) << std::hex << static_cast<int>(c);
  }
  for (const char32_t c :
       {U'1', U' ', U'_', U'-', U'\u0301', U'\u00d7', U'\u30fb', U'\U0001F600'}) {
    EXPECT_FALSE(is_unicode_letter(c)) << std::hex << static_cast<int>(c);
  }
}

TEST(UnicodeClassTest, ClassifiesNumbersAsCategoryN) {
  for (const char32_t c : {U'0', U'9', U'\u00b2', U'\u00bd', U'\u0663', U'\u2163', U'\uff15'}) {
    EXPECT_TRUE(is_unicode_number(c)) << std::hex << static_cast<int>(c);
  }
  for (const char32_t c : {U'a', U'.', U'\u4e00'}) EXPECT_FALSE(is_unicode_number(c));
}

TEST(UnicodeClassTest, SeparatesWhiteSpaceFromPythonSpace) {
  for (const char32_t c : {U' ', U'\t', U'\n', U'\u0085', U'\u00a0', U'\u2003', U'\u3000'}) {
    EXPECT_TRUE(is_unicode_white_space(c));
    EXPECT_TRUE(is_python_space(c));
  }
  EXPECT_FALSE(is_unicode_white_space(U'\x1c'));
  EXPECT_TRUE(is_python_space(U'\x1c'));
  EXPECT_FALSE(is_python_space(U'\u200b'));  // Zero-width space is not a space to Python.
}

TEST(UnicodeClassTest, LowersAsPythonStrLower) {
  EXPECT_EQ(python_lower(U"ABC \u00c0\u00de \u0100\u0178 \u0391\u03a9 \u0410\u042f\u0401"),
            U"abc \u00e0\u00fe \u0101\u00ff \u03b1\u03c9 \u0430\u044f\u0451");
  EXPECT_EQ(python_lower(U"\u0130"), U"i\u0307");
  EXPECT_EQ(python_lower(U"\u03a3\u039f\u03a3 \u03a3"), U"\u03c3\u03bf\u03c2 \u03c3");
  EXPECT_EQ(python_lower(U"\uff21\u65e5\U0001F600"), U"\uff41\u65e5\U0001F600");
}

}  // namespace
}  // namespace vlpg
