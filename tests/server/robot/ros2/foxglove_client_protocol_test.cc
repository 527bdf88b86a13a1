#include "server/robot/ros2/foxglove_client_protocol.h"

#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "server/robot/ros2/foxglove_client.h"

namespace vlpg::server::robot::ros2 {
namespace {

using Json = nlohmann::json;

TEST(FoxgloveClientProtocolTest, ParsesServerInfoAndAdvertise) {
  const ServerMessage info = parse_server_message(
      R"({"op":"serverInfo","name":"foxglove_bridge","capabilities":["clientPublish","services"],)"
      R"("supportedEncodings":["cdr"],"sessionId":"1"})");
  ASSERT_TRUE(std::holds_alternative<ServerInfo>(info));
  EXPECT_TRUE(std::get<ServerInfo>(info).has("clientPublish"));
  EXPECT_FALSE(std::get<ServerInfo>(info).has("time"));

  const ServerMessage adv = parse_server_message(
      R"({"op":"advertise","channels":[{"id":3,"topic":"/odom","encoding":"cdr",)"
      R"("schemaName":"nav_msgs/msg/Odometry","schema":"...","schemaEncoding":"ros2msg"},)"
      R"({"id":-1,"topic":"/bad"},{"id":4}]})");
  ASSERT_TRUE(std::holds_alternative<Advertise>(adv));
  const auto& channels = std::get<Advertise>(adv).channels;
  ASSERT_EQ(channels.size(), 1U) << "malformed channels are left out";
  EXPECT_EQ(channels[0].id, 3U);
  EXPECT_EQ(channels[0].schema_name, "nav_msgs/msg/Odometry");
  EXPECT_EQ(channels[0].schema_encoding, "ros2msg");
}

TEST(FoxgloveClientProtocolTest, OtherMessagesAreIgnoredOrRefused) {
  EXPECT_TRUE(std::holds_alternative<Ignored>(parse_server_message(R"({"op":"time"})")));
  EXPECT_TRUE(std::holds_alternative<ServerProtocolError>(parse_server_message("[1]")));
  EXPECT_TRUE(std::holds_alternative<ServerProtocolError>(parse_server_message("{")));
  const ServerMessage u = parse_server_message(R"({"op":"unadvertise","channelIds":[3,4]})");
  ASSERT_TRUE(std::holds_alternative<Unadvertise>(u));
  EXPECT_EQ(std::get<Unadvertise>(u).channel_ids.size(), 2U);
}

TEST(FoxgloveClientProtocolTest, MessageDataFramesRoundTheirHeader) {
  std::string frame(13, '\0');
  frame[0] = 1;
  const std::uint32_t sub = 7;
  const std::uint64_t ts = 1234567890123ULL;
  std::memcpy(frame.data() + 1, &sub, 4);
  std::memcpy(frame.data() + 5, &ts, 8);
  frame += "payload";
  MessageData m;
  ASSERT_TRUE(parse_message_data(frame, m));
  EXPECT_EQ(m.subscription_id, 7U);
  EXPECT_EQ(m.timestamp_ns, ts);
  EXPECT_EQ(m.payload, "payload");
  EXPECT_FALSE(parse_message_data(frame.substr(0, 12), m));
  frame[0] = 2;  // Time.
  EXPECT_FALSE(parse_message_data(frame, m));
}

TEST(FoxgloveClientProtocolTest, ClientMessagesFollowTheSpec) {
  EXPECT_EQ(Json::parse(subscribe_message(2, 9)),
            Json::parse(R"({"op":"subscribe","subscriptions":[{"id":2,"channelId":9}]})"));
  EXPECT_EQ(Json::parse(client_advertise_message({1, "/cmd_vel", "geometry_msgs/msg/Twist"})),
            Json::parse(R"({"op":"advertise","channels":[{"id":1,"topic":"/cmd_vel",)"
                        R"("encoding":"cdr","schemaName":"geometry_msgs/msg/Twist"}]})"));
  EXPECT_EQ(Json::parse(client_unadvertise_message(1)),
            Json::parse(R"({"op":"unadvertise","channelIds":[1]})"));
  const std::string data = client_message_data(258, "xy");
  EXPECT_EQ(data, std::string("\x01\x02\x01\x00\x00xy", 7));
}

TEST(BridgeUrlTest, ParsesHostPortAndPath) {
  const BridgeUrl a = parse_bridge_url("ws://robot.local:9090/bridge");
  EXPECT_EQ(a.host, "robot.local");
  EXPECT_EQ(a.port, "9090");
  EXPECT_EQ(a.target, "/bridge");
  const BridgeUrl b = parse_bridge_url("ws://10.0.0.5");
  EXPECT_EQ(b.port, "8765") << "foxglove_bridge's default port";
  EXPECT_EQ(b.target, "/");
  const BridgeUrl c = parse_bridge_url("ws://[::1]:8765");
  EXPECT_EQ(c.host, "::1");
  EXPECT_EQ(c.port, "8765");
  EXPECT_THROW(parse_bridge_url("wss://robot:8765"), BridgeUrlError);
  EXPECT_THROW(parse_bridge_url("ws://:8765"), BridgeUrlError);
  EXPECT_THROW(parse_bridge_url("ws://robot:99999"), BridgeUrlError);
  EXPECT_THROW(parse_bridge_url("ws://robot:x"), BridgeUrlError);
}

}  // namespace
}  // namespace vlpg::server::robot::ros2
