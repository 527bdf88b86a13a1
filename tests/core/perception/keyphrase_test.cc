#include "core/perception/keyphrase.h"

#include <gtest/gtest.h>

namespace vlpg {
namespace {

TEST(KeyphraseTest, ExtractsTheObjectFromTheIssuesCommands) {
  EXPECT_EQ(extract_object_phrase("view the stove"), "stove");
  EXPECT_EQ(extract_object_phrase("go look at the stove"), "stove");
  EXPECT_EQ(extract_object_phrase("did I leave the stove on?"), "stove");
  EXPECT_EQ(extract_object_phrase("where is my couch"), "couch");
}

TEST(KeyphraseTest, KeepsMultiWordObjectsAndPlainPhrases) {
  EXPECT_EQ(extract_object_phrase("Please find the Buddha statue."), "buddha statue");
  EXPECT_EQ(extract_object_phrase("Can you show me the bar stool, please?"), "bar stool");
  EXPECT_EQ(extract_object_phrase("stove"), "stove");
  EXPECT_EQ(extract_object_phrase("  coffee   table "), "coffee table");
  EXPECT_EQ(extract_object_phrase("where's the TV"), "tv");
  // A trailing particle is only stripped when something is left before it.
  EXPECT_EQ(extract_object_phrase("view the light on the porch"), "light on the porch");
}

TEST(KeyphraseTest, ACommandWithoutAnObjectIsAClearError) {
  for (const char* command : {"", "go", "look around please", "view the", "?!", "hello there",
                              "hi robot", "thank you", "show me something"}) {
    SCOPED_TRACE(command);
    try {
      extract_object_phrase(command);
      FAIL() << "no error";
    } catch (const NoObjectPhrase& e) {
      EXPECT_NE(std::string(e.what()).find("no object phrase"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace vlpg
