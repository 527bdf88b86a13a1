#include "core/perception/clip/clip_text_normalizer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/perception/clip/utf8.h"

namespace vlpg {
namespace {

std::vector<std::string> words(std::string_view text) {
  const std::u32string normalized = normalize_clip_text(text);
  std::vector<std::string> out;
  for (const auto word : split_clip_words(normalized)) out.push_back(encode_utf8(word));
  return out;
}

using Words = std::vector<std::string>;

TEST(ClipTextNormalizerTest, UnescapesTwiceStripsCollapsesAndLowers) {
  EXPECT_EQ(normalize_clip_text("  Salt &amp;amp;\t\n PEPPER\u3000 "), U"salt & pepper");
  EXPECT_EQ(normalize_clip_text("\x1c a \x1c"), U"a");  // str.strip() removes U+001C..U+001F.
  EXPECT_EQ(normalize_clip_text(""), U"");
}

TEST(ClipTextNormalizerTest, SplitsLettersDigitsAndPunctuationRuns) {
  EXPECT_EQ(words("Did I leave the stove on?"),
            (Words{"did", "i", "leave", "the", "stove", "on", "?"}));
  EXPECT_EQ(words("3.14 and 42!!"), (Words{"3", ".", "1", "4", "and", "4", "2", "!!"}));
  EXPECT_EQ(words("hyphen-ated under_scores"),
            (Words{"hyphen", "-", "ated", "under", "_", "scores"}));
  EXPECT_EQ(words("日本語のテキスト"), (Words{"日本語のテキスト"}));
  EXPECT_EQ(words("emoji 😀😀 test"), (Words{"emoji", "😀😀", "test"}));
}

TEST(ClipTextNormalizerTest, SplitsContractionsBeforeLetters) {
  EXPECT_EQ(words("It's don't we'll I'M"),
            (Words{"it", "'s", "don", "'t", "we", "'ll", "i", "'m"}));
  // After punctuation the apostrophe joins the punctuation run, as the regex alternation does.
  EXPECT_EQ(words("!'s"), (Words{"!'", "s"}));
}

TEST(ClipTextNormalizerTest, KeepsSpecialTokensWhole) {
  EXPECT_EQ(words("<|startoftext|>a cat<|endoftext|>"),
            (Words{"<|startoftext|>", "a", "cat", "<|endoftext|>"}));
  EXPECT_EQ(words("<|other|>"), (Words{"<|", "other", "|>"}));
}

}  // namespace
}  // namespace vlpg
