#include "core/perception/clip/html_unescape.h"

#include <gtest/gtest.h>

namespace vlpg {
namespace {

// Expected values are Python 3.11's html.unescape() of the same strings.
TEST(HtmlUnescapeTest, ResolvesNamedReferences) {
  EXPECT_EQ(html_unescape(U"salt &amp; pepper"), U"salt & pepper");
  EXPECT_EQ(html_unescape(U"&lt;b&gt; &quot;x&quot; &apos;y&apos;"), U"<b> \"x\" 'y'");
  EXPECT_EQ(html_unescape(U"caf&eacute;&hellip;"), U"café…");
}

TEST(HtmlUnescapeTest, LegacyNamesMatchWithoutSemicolonAndAsPrefixes) {
  EXPECT_EQ(html_unescape(U"&amp &copy2024 &notit;"), U"& ©2024 ¬it;");
  EXPECT_EQ(html_unescape(U"&apos"), U"&apos");  // Not legacy: needs the ';'.
}

TEST(HtmlUnescapeTest, LeavesUnknownAndIncompleteReferences) {
  EXPECT_EQ(html_unescape(U"&unknownname; & &# &#x; &;"), U"&unknownname; & &# &#x; &;");
}

TEST(HtmlUnescapeTest, ResolvesNumericReferencesAsPython) {
  EXPECT_EQ(html_unescape(U"&#38;&#x26;&#X26&#233;x"), U"&&&éx");
  EXPECT_EQ(html_unescape(U"&#128;&#150;"), U"€–");  // Windows-1252 for C1 controls.
  EXPECT_EQ(html_unescape(U"&#0;&#xD800;&#1114112;&#99999999999999999999;"),
            U"\uFFFD\uFFFD\uFFFD\uFFFD");
  EXPECT_EQ(html_unescape(U"a&#1;b&#xFFFF;c&#13;"), U"abc\r");
}

TEST(HtmlUnescapeTest, UnescapesOnlyOnePass) { EXPECT_EQ(html_unescape(U"&amp;amp;"), U"&amp;"); }

}  // namespace
}  // namespace vlpg
