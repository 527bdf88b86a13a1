#include "server/http/origin_policy.h"

#include <gtest/gtest.h>

namespace vlpg::server::http {
namespace {

TEST(HostNameTest, TakesTheNameOutOfAHostHeader) {
  EXPECT_EQ(host_name("127.0.0.1:8080"), "127.0.0.1");
  EXPECT_EQ(host_name("LocalHost."), "localhost");
  EXPECT_EQ(host_name("[::1]:8080"), "::1");
  EXPECT_EQ(host_name("robot.local"), "robot.local");
  EXPECT_EQ(host_name(""), "");
  EXPECT_EQ(host_name("::1"), "");        // An IPv6 address needs its brackets.
  EXPECT_EQ(host_name("a:b"), "");        // The port is digits.
  EXPECT_EQ(host_name("[::1"), "");       // Unclosed.
  EXPECT_EQ(host_name("[nope]:80"), "");  // Brackets hold an IPv6 address.
  EXPECT_EQ(host_name("evil/x:80"), "");  // Not a name.
  EXPECT_EQ(host_name("a b"), "");
}

TEST(OriginPolicyTest, HostMustNameThisServiceSoDnsRebindingFails) {
  const OriginPolicy policy("127.0.0.1", {"Robot.Local"}, {});
  for (const char* ok : {"", "127.0.0.1:8080", "localhost:8080", "LOCALHOST", "app.localhost:1",
                         "[::1]:8080", "127.1.2.3", "robot.local:8080", "ROBOT.local"}) {
    EXPECT_TRUE(policy.host_allowed(ok, "127.0.0.1")) << ok;
  }
  for (const char* refused : {"evil.example:8080", "evil.example", "localhost.evil.example",
                              "192.168.1.5:8080", "x", "[::1", "robot.local.evil"}) {
    EXPECT_FALSE(policy.host_allowed(refused, "127.0.0.1")) << refused;
  }
}

TEST(OriginPolicyTest, TheBoundAndTheConnectionsOwnAddressesAreThisService) {
  const OriginPolicy lan("192.168.1.5", {}, {});
  EXPECT_TRUE(lan.host_allowed("192.168.1.5:8080", "192.168.1.5"));
  const OriginPolicy any("0.0.0.0", {}, {});
  EXPECT_FALSE(any.host_allowed("0.0.0.0:8080", "10.0.0.2"));  // Unspecified is no address.
  EXPECT_TRUE(any.host_allowed("10.0.0.2:8080", "10.0.0.2"));
  EXPECT_TRUE(any.host_allowed("10.0.0.2:8080", "::ffff:10.0.0.2"));  // A dual-stack socket.
  EXPECT_FALSE(any.host_allowed("10.0.0.3:8080", "10.0.0.2"));
}

TEST(OriginPolicyTest, OnlyTheServicesOwnOriginOrAnAllowedOneMayWrite) {
  const OriginPolicy policy("127.0.0.1", {}, {"https://app.foxglove.dev"});
  EXPECT_TRUE(policy.origin_allowed("", "127.0.0.1:8080"));  // Robots, tools, curl.
  EXPECT_TRUE(policy.origin_allowed("http://127.0.0.1:8080", "127.0.0.1:8080"));
  EXPECT_TRUE(policy.origin_allowed("HTTP://LOCALHOST:8080", "localhost:8080"));
  EXPECT_TRUE(policy.origin_allowed("https://robot.local", "robot.local"));  // A TLS proxy.
  EXPECT_TRUE(policy.origin_allowed("https://app.foxglove.dev", "127.0.0.1:8080"));
  EXPECT_FALSE(policy.origin_allowed("http://evil.example", "127.0.0.1:8080"));
  EXPECT_FALSE(policy.origin_allowed("http://127.0.0.1:9999", "127.0.0.1:8080"));  // Port.
  EXPECT_FALSE(policy.origin_allowed("http://localhost:8080", "127.0.0.1:8080"));
  EXPECT_FALSE(policy.origin_allowed("null", "127.0.0.1:8080"));
  EXPECT_FALSE(policy.origin_allowed("http://127.0.0.1:8080", ""));
  EXPECT_FALSE(policy.origin_allowed("ws://127.0.0.1:8080", "127.0.0.1:8080"));
}

TEST(ValidOriginTest, IsASchemeAndAHost) {
  EXPECT_TRUE(valid_origin("https://app.foxglove.dev"));
  EXPECT_TRUE(valid_origin("http://[::1]:8080"));
  EXPECT_FALSE(valid_origin("app.foxglove.dev"));
  EXPECT_FALSE(valid_origin("https://app.foxglove.dev/"));
  EXPECT_FALSE(valid_origin("ftp://x"));
  EXPECT_FALSE(valid_origin("https://"));
}

}  // namespace
}  // namespace vlpg::server::http
