#include "core/perception/clip/text_embedding_cache.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vlpg {
namespace {

TEST(TextEmbeddingCacheTest, KeepsTheMostRecentlyUsedPrompts) {
  TextEmbeddingCache cache(2);
  cache.insert("a stove", {1.0f});
  cache.insert("a sofa", {2.0f});
  ASSERT_TRUE(cache.find("a stove"));  // Now the most recent: "a sofa" goes first.
  cache.insert("a bed", {3.0f});
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_FALSE(cache.find("a sofa"));
  EXPECT_EQ(cache.find("a stove"), (std::vector<float>{1.0f}));
  EXPECT_EQ(cache.find("a bed"), (std::vector<float>{3.0f}));
  EXPECT_EQ(cache.hits(), 3u);
}

TEST(TextEmbeddingCacheTest, ReplacesAnEntryAndKeepsNothingAtCapacityZero) {
  TextEmbeddingCache cache(2);
  cache.insert("a stove", {1.0f});
  cache.insert("a stove", {4.0f});
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_EQ(cache.find("a stove"), (std::vector<float>{4.0f}));
  TextEmbeddingCache none(0);
  none.insert("a stove", {1.0f});
  EXPECT_EQ(none.size(), 0u);
  EXPECT_FALSE(none.find("a stove"));
}

}  // namespace
}  // namespace vlpg
