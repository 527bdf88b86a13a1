#include "server/foxglove/foxglove_protocol.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "server/foxglove/foxglove_channel.h"
#include "server/foxglove/foxglove_messages.h"
#include "server/foxglove/foxglove_scene.h"
#include "server/foxglove/foxglove_schemas.h"

namespace vlpg::server::foxglove {
namespace {

using nlohmann::json;

std::string error_of(const ClientMessage& m) {
  const auto* e = std::get_if<ProtocolError>(&m);
  return e ? e->message : "";
}

TEST(FoxgloveProtocolTest, ParsesSubscribeAndUnsubscribe) {
  const ClientMessage m = parse_client_message(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":7,"channelId":1}]})");
  const auto* s = std::get_if<Subscribe>(&m);
  ASSERT_NE(s, nullptr) << error_of(m);
  ASSERT_EQ(s->subscriptions.size(), 2u);
  EXPECT_EQ(s->subscriptions[1].id, 7u);
  EXPECT_EQ(s->subscriptions[1].channel_id, 1u);
  const ClientMessage u = parse_client_message(R"({"op":"unsubscribe","subscriptionIds":[7]})");
  ASSERT_TRUE(std::holds_alternative<Unsubscribe>(u));
  EXPECT_EQ(std::get<Unsubscribe>(u).subscription_ids.front(), 7u);
}

TEST(FoxgloveProtocolTest, NamesWhatIsWrongWithAMalformedMessage) {
  EXPECT_EQ(error_of(parse_client_message("not json")), "malformed JSON");
  EXPECT_EQ(error_of(parse_client_message("[1]")), "a text message must be a JSON object");
  EXPECT_EQ(error_of(parse_client_message(R"({"subscriptions":[]})")),
            "a text message needs a string field \"op\"");
  EXPECT_EQ(error_of(parse_client_message(R"({"op":"subscribe"})")),
            "subscribe: subscriptions must be an array");
  EXPECT_EQ(error_of(parse_client_message(R"({"op":"subscribe","subscriptions":[{"id":-1}]})")),
            "subscribe: subscriptions[0].id must be an integer in [0, 2^32)");
  EXPECT_EQ(error_of(parse_client_message(R"({"op":"unsubscribe","subscriptionIds":["a"]})")),
            "unsubscribe: subscriptionIds must hold integers in [0, 2^32)");
  EXPECT_EQ(error_of(parse_client_message(R"({"op":"getParameters"})")),
            "unsupported op \"getParameters\"");
}

TEST(FoxgloveProtocolTest, BinaryFramesAreLittleEndian) {
  const std::string header = message_data_header(0x01020304u, 0x1122334455667788ull);
  ASSERT_EQ(header.size(), kMessageDataHeaderBytes);
  EXPECT_EQ(header, std::string("\x01\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11", 13));
  const auto data = parse_client_binary(std::string("\x01\x05\x00\x00\x00{}", 7));
  ASSERT_TRUE(std::holds_alternative<ClientMessageData>(data));
  EXPECT_EQ(std::get<ClientMessageData>(data).channel_id, 5u);
  EXPECT_EQ(std::get<ClientMessageData>(data).payload, "{}");
  EXPECT_TRUE(std::holds_alternative<ProtocolError>(parse_client_binary("\x02")));
  EXPECT_TRUE(std::holds_alternative<ProtocolError>(parse_client_binary("\x01\x01")));
}

// Every field 'schema' requires is in 'value', recursively (objects and arrays of objects).
void expect_required(const json& schema, const json& value, const std::string& where) {
  if (schema.contains("items") && value.is_array()) {
    for (const json& item : value) expect_required(schema["items"], item, where + "[]");
    return;
  }
  if (!schema.contains("properties") || !value.is_object()) return;
  for (const json& field : schema.value("required", json::array())) {
    const std::string name = field.get<std::string>();
    ASSERT_TRUE(value.contains(name)) << where << " lacks " << name;
    expect_required(schema["properties"][name], value[name], where + "." + name);
  }
}

TEST(FoxgloveMessagesTest, MessagesCarryEveryFieldTheirSchemaRequires) {
  const OccupancyGrid map = OccupancyGrid::filled(4, 3, 0.05, {1.0, 2.0, 0.0}, 0);
  expect_required(json_schema("foxglove.Grid"), occupancy_grid(map, 1.5), "grid");
  const Pose2 pose{1.0, 2.0, 0.5};
  expect_required(json_schema("foxglove.PoseInFrame"), pose_in_frame(pose, 1.5), "pose");
  expect_required(json_schema("foxglove.FrameTransform"), frame_transform(pose, 1.5), "tf");
  const json frame = {{"stamp", 2.0},
                      {"jpeg", "AAAA"},
                      {"detection",
                       {{"u_min", 10},
                        {"v_min", 20},
                        {"u_max", 30},
                        {"v_max", 40},
                        {"score", 0.9},
                        {"label", "stove"}}}};
  expect_required(json_schema("foxglove.CompressedImage"), compressed_image(frame), "image");
  const json annotations = image_annotations(frame);
  expect_required(json_schema("foxglove.ImageAnnotations"), annotations, "annotations");
  EXPECT_EQ(annotations["points"][0]["points"].size(), 4u);
  EXPECT_EQ(annotations["texts"][0]["text"], "stove 0.90");
  const std::vector<Node> nodes = {{1, 0.0, pose}, {2, 0.0, {3.0, 1.0, 0.0}}};
  const json scene = nodes_scene(nodes, {{2, 0.8}}, "stove", 1.5);
  expect_required(json_schema("foxglove.SceneUpdate"), scene, "nodes");
  EXPECT_EQ(scene["entities"][0]["arrows"].size(), 2u);
  expect_required(json_schema("foxglove.SceneUpdate"),
                  viewpoint_scene(pose, &map, ViewpointSceneOptions{}, 1.5), "viewpoint");
  const json event = {{"type", "succeeded"}, {"stamp", 3.0}, {"mission_id", 4}, {"message", "ok"}};
  expect_required(json_schema("vlpg.MissionEvent"), mission_event(9, event), "event");
  expect_required(json_schema("foxglove.Log"), mission_log(event), "log");
}

TEST(FoxgloveMessagesTest, RobotSecondsBecomeFoxgloveTime) {
  EXPECT_EQ(foxglove_time(12.25), (json{{"sec", 12}, {"nsec", 250000000}}));
  EXPECT_EQ(timestamp_ns(-1.0), 0u);
}

TEST(FoxgloveChannelTest, EveryChannelIsAdvertisedWithItsSchema) {
  const json channels = advertised_channels();
  ASSERT_EQ(channels.size(), kChannelCount);
  for (const json& c : channels) {
    const json schema = json::parse(c["schema"].get<std::string>());
    EXPECT_EQ(schema["title"], c["schemaName"]) << c["topic"];
    EXPECT_EQ(channel_id(*channel_from_id(c["id"].get<std::uint32_t>())), c["id"]);
  }
  EXPECT_FALSE(channel_from_id(0));
  EXPECT_FALSE(channel_from_id(kChannelCount + 1));
}

}  // namespace
}  // namespace vlpg::server::foxglove
