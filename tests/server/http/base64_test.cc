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

// Found by tests/fuzz/base64_fuzzer (corpus/base64/crash_nonzero_pad_bits.txt): text whose
// padded quantum has non-zero bits after the last byte decoded as if they were zero.
TEST(Base64Test, RejectsNonZeroBitsAfterTheLastByte) {
  EXPECT_EQ(base64_decode("QQ=="), "A");
  EXPECT_FALSE(base64_decode("QR=="));
  EXPECT_FALSE(base64_decode("AGT/MgBkzI=="));
  EXPECT_EQ(base64_decode("QUI="), "AB");
  EXPECT_FALSE(base64_decode("QUJ="));
}

}  // namespace
}  // namespace vlpg::server::http
