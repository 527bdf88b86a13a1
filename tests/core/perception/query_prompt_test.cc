#include "core/perception/query_prompt.h"

#include <gtest/gtest.h>

namespace vlpg {
namespace {

TEST(QueryPromptTest, ThePromptsArePaperSectionIIIBsTexts) {
  EXPECT_EQ(object_prompt("stove"), "A photo of stove");
  EXPECT_EQ(object_prompt("Buddha statue"), "A photo of Buddha statue");
  EXPECT_EQ(other_prompt(), "A photo of something else");
}

}  // namespace
}  // namespace vlpg
