#include "core/perception/clip/clip_tokenizer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace vlpg {
namespace {

const std::filesystem::path kClipDir = std::filesystem::path(VLPG_SHARED_DIR) / "clip";

const ClipTokenizer& tokenizer() {
  static const ClipTokenizer loaded =
      ClipTokenizer::load(kClipDir / "bpe_simple_vocab_16e6.txt.gz");
  return loaded;
}

nlohmann::json reference_cases() {
  std::ifstream in(kClipDir / "tokenizer_vectors.json");
  return nlohmann::json::parse(in).at("cases");
}

std::filesystem::path write_gzip(const std::string& name, const std::string& content) {
  auto path = std::filesystem::path(testing::TempDir()) / name;
  gzFile file = gzopen(path.c_str(), "wb");
  gzwrite(file, content.data(), static_cast<unsigned>(content.size()));
  gzclose(file);
  return path;
}

TEST(ClipTokenizerTest, ReproducesEveryReferenceCase) {
  const nlohmann::json cases = reference_cases();
  ASSERT_EQ(cases.size(), 30u);
  for (const auto& c : cases) {
    const auto text = c.at("text").get<std::string>();
    SCOPED_TRACE(text);
    const auto tokens = c.at("tokens").get<std::vector<int>>();
    const std::vector<int> bpe(tokens.begin() + 1, tokens.end() - 1);
    EXPECT_EQ(tokenizer().encode(text), bpe);
    EXPECT_EQ(tokenizer().tokenize(text), c.at("context_77").get<std::vector<int>>());
  }
}

TEST(ClipTokenizerTest, WrapsInStartAndEndAndPadsWithZeros) {
  const std::vector<int> ids = tokenizer().tokenize("a photo of a cat", 10);
  const std::vector<int> body = tokenizer().encode("a photo of a cat");
  ASSERT_EQ(ids.size(), 10u);
  EXPECT_EQ(ids.front(), ClipTokenizer::kStartOfText);
  EXPECT_EQ(std::vector<int>(ids.begin() + 1, ids.begin() + 1 + body.size()), body);
  EXPECT_EQ(ids[body.size() + 1], ClipTokenizer::kEndOfText);
  for (std::size_t i = body.size() + 2; i < ids.size(); ++i) EXPECT_EQ(ids[i], 0);
}

TEST(ClipTokenizerTest, TruncatesWithTheEndTokenLast) {
  const std::vector<int> body = tokenizer().encode("a photo of a cat");  // 5 ids.
  EXPECT_EQ(
      tokenizer().tokenize("a photo of a cat", 4),
      (std::vector<int>{ClipTokenizer::kStartOfText, body[0], body[1], ClipTokenizer::kEndOfText}));
  EXPECT_EQ(tokenizer().tokenize("a photo of a cat", 1),
            (std::vector<int>{ClipTokenizer::kEndOfText}));
  EXPECT_EQ(tokenizer().tokenize("", 2),
            (std::vector<int>{ClipTokenizer::kStartOfText, ClipTokenizer::kEndOfText}));
}

TEST(ClipTokenizerTest, RejectsAContextLengthBelowOne) {
  EXPECT_THROW(tokenizer().tokenize("cat", 0), std::invalid_argument);
  try {
    tokenizer().tokenize("cat", -3);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-3"), std::string::npos) << e.what();
  }
}

TEST(ClipTokenizerTest, SpecialTokensInTheTextMapToTheirIds) {
  EXPECT_EQ(tokenizer().encode("<|startoftext|>cat<|endoftext|>"),
            (std::vector<int>{ClipTokenizer::kStartOfText, tokenizer().encode("cat")[0],
                              ClipTokenizer::kEndOfText}));
  // Upper case is lowered before the pattern runs, as in the reference.
  EXPECT_EQ(tokenizer().encode("<|EndOfText|>"), (std::vector<int>{ClipTokenizer::kEndOfText}));
}

TEST(ClipTokenizerTest, CleansTextAsTheReferenceDoes) {
  const ClipTokenizer& t = tokenizer();
  // html.unescape twice, then whitespace collapse (Unicode spaces too), then str.lower().
  EXPECT_EQ(t.encode("salt &amp; pepper"), t.encode("salt & pepper"));
  EXPECT_EQ(t.encode("salt &amp;amp; pepper"), t.encode("salt & pepper"));
  EXPECT_EQ(t.encode("caf&eacute; &#233;t&#xE9;"), t.encode("café été"));
  EXPECT_EQ(t.encode("\u00a0bar\u3000stool\u2003 "), t.encode("bar stool"));
  EXPECT_EQ(t.encode("ÉCOLE ÀÎÕ ΣΟΦΙΑ ДОМ"), t.encode("école àîõ σοφια дом"));
  EXPECT_EQ(t.encode("ΟΔΟΣ"), t.encode("οδος"));  // Final sigma, as Python lowers it.
}

TEST(ClipTokenizerTest, MalformedUtf8BecomesReplacementCharacters) {
  EXPECT_EQ(tokenizer().encode("a\xff"), tokenizer().encode("a\xef\xbf\xbd"));
  EXPECT_EQ(tokenizer().encode("\xc3"), tokenizer().encode("\xef\xbf\xbd"));
}

TEST(ClipTokenizerTest, IsSafeForConcurrentUse) {
  const std::vector<int> expected = tokenizer().tokenize("Did I leave the stove on?");
  std::vector<std::vector<int>> results(4);
  std::vector<std::thread> threads;
  threads.reserve(results.size());
  for (auto& result : results) {
    threads.emplace_back([&result] {
      for (int i = 0; i < 50; ++i) result = tokenizer().tokenize("Did I leave the stove on?");
    });
  }
  for (auto& thread : threads) thread.join();
  for (const auto& result : results) EXPECT_EQ(result, expected);
}

TEST(ClipTokenizerTest, AMissingFileIsAnErrorNamingIt) {
  const std::string path = "/nonexistent/bpe_simple_vocab_16e6.txt.gz";
  try {
    ClipTokenizer::load(path);
    FAIL() << "no error";
  } catch (const ClipTokenizerError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ClipTokenizerTest, AShortFileIsAnErrorNamingTheLineCount) {
  const auto path = write_gzip("short_merges.txt.gz", "#version: 0.2\ni n\nt h\n");
  try {
    ClipTokenizer::load(path);
    FAIL() << "no error";
  } catch (const ClipTokenizerError& e) {
    EXPECT_NE(std::string(e.what()).find("has 4 lines"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(ClipTokenizerTest, AMalformedMergeIsAnErrorNamingTheLine) {
  std::string content = "#version: 0.2\ni n\nthree fields here\n";
  for (int i = 0; i < 49000; ++i) content += "a b\n";
  const auto path = write_gzip("malformed_merges.txt.gz", content);
  try {
    ClipTokenizer::load(path);
    FAIL() << "no error";
  } catch (const ClipTokenizerError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("three fields here"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vlpg
