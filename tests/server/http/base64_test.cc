#include "server/http/base64.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vlpg::server::http {
namespace {

TEST(Base64Test, RoundTripsAndRejectsNonCanonicalText) {
  for (const std::string& s :
       std::vector<std::string>{"", "a", "ab", "abc", "abcd", std::string("\0\xff\x80", 3)}) {
    EXPECT_EQ(base64_decode(base64_encode(s)), s);
  }
  EXPECT_EQ(base64_encode("abc"), "YWJj");
  EXPECT_EQ(base64_encode("ab"), "YWI=");
  EXPECT_FALSE(base64_decode("YWJ"));
  EXPECT_FALSE(base64_decode("Y=Jj"));
  EXPECT_FALSE(base64_decode("YW!j"));
}

}  // namespace
}  // namespace vlpg::server::http
