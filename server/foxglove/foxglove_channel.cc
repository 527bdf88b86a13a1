#include "server/foxglove/foxglove_channel.h"

#include <array>
#include <nlohmann/json.hpp>

#include "server/foxglove/foxglove_schemas.h"

namespace vlpg::server::foxglove {
namespace {

struct ChannelInfo {
  const char* topic;
  const char* schema_name;
};

constexpr std::array<ChannelInfo, kChannelCount> kChannels = {{
    {"/map", "foxglove.Grid"},
    {"/probability_map", "foxglove.Grid"},
    {"/robot/pose", "foxglove.PoseInFrame"},
    {"/robot/trail", "foxglove.PosesInFrame"},
    {"/tf", "foxglove.FrameTransform"},
    {"/vlpg/nodes", "foxglove.SceneUpdate"},
    {"/vlpg/viewpoint", "foxglove.SceneUpdate"},
    {"/camera/image", "foxglove.CompressedImage"},
    {"/camera/annotations", "foxglove.ImageAnnotations"},
    {"/mission/events", "vlpg.MissionEvent"},
    {"/mission/log", "foxglove.Log"},
}};

const ChannelInfo& info(Channel channel) { return kChannels[static_cast<std::size_t>(channel)]; }

}  // namespace

const char* topic(Channel channel) { return info(channel).topic; }
const char* schema_name(Channel channel) { return info(channel).schema_name; }
bool is_latest_only(Channel channel) {
  return channel != Channel::kEvents && channel != Channel::kLog;
}

std::uint32_t channel_id(Channel channel) { return static_cast<std::uint32_t>(channel) + 1; }

std::optional<Channel> channel_from_id(std::uint32_t id) {
  if (id < 1 || id > kChannelCount) return std::nullopt;
  return static_cast<Channel>(id - 1);
}

nlohmann::json advertised_channels() {
  nlohmann::json channels = nlohmann::json::array();
  for (std::size_t i = 0; i < kChannelCount; ++i) {
    const auto channel = static_cast<Channel>(i);
    channels.push_back({{"id", channel_id(channel)},
                        {"topic", topic(channel)},
                        {"encoding", "json"},
                        {"schemaName", schema_name(channel)},
                        {"schema", json_schema(schema_name(channel)).dump()},
                        {"schemaEncoding", "jsonschema"}});
  }
  return channels;
}

}  // namespace vlpg::server::foxglove
