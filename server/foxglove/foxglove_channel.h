#ifndef VLPG_SERVER_FOXGLOVE_FOXGLOVE_CHANNEL_H_
#define VLPG_SERVER_FOXGLOVE_FOXGLOVE_CHANNEL_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

namespace vlpg::server::foxglove {

// The channels the Foxglove endpoint advertises (docs/foxglove.md). Every one but
// kEvents and kLog is latest-only for a slow client, as the dashboard stream's pose/map/frame
// topics.
enum class Channel {
  kMap,             // /map: the occupancy map, foxglove.Grid (int8, -1 unknown, 0..100 %).
  kProbabilityMap,  // /probability_map: the local search's p_l, foxglove.Grid (uint8, 255 p_l).
  kPose,            // /robot/pose: the pose estimate, foxglove.PoseInFrame.
  kTrail,           // /robot/trail: where the robot went, foxglove.PosesInFrame.
  kTransform,       // /tf: map -> base_link, foxglove.FrameTransform.
  kNodes,           // /vlpg/nodes: the graph's nodes coloured by the query, foxglove.SceneUpdate.
  kViewpoint,       // /vlpg/viewpoint: the chosen viewpoint and its FOV, foxglove.SceneUpdate.
  kImage,           // /camera/image: JPEG frames, foxglove.CompressedImage.
  kAnnotations,     // /camera/annotations: the detection box, foxglove.ImageAnnotations.
  kEvents,          // /mission/events: mission events, vlpg.MissionEvent (sequenced).
  kLog,  // /mission/log: the events' messages for the Log panel, foxglove.Log (sequenced).
};
inline constexpr std::size_t kChannelCount = 11;

const char* topic(Channel channel);
const char* schema_name(Channel channel);
bool is_latest_only(Channel channel);
// The advertised channel id: 1 + the enumerator's index.
std::uint32_t channel_id(Channel channel);
std::optional<Channel> channel_from_id(std::uint32_t id);

// One message of a channel: its JSON payload (already serialized, shared by every client) and
// the Message Data timestamp.
struct ChannelMessage {
  Channel channel = Channel::kEvents;
  std::uint64_t timestamp_ns = 0;
  std::shared_ptr<const std::string> payload;
};

// The "channels" array of the Advertise message: id, topic, encoding "json", schemaName,
// schema (a JSON Schema, foxglove_schemas.h) and schemaEncoding "jsonschema".
nlohmann::json advertised_channels();

}  // namespace vlpg::server::foxglove

#endif  // VLPG_SERVER_FOXGLOVE_FOXGLOVE_CHANNEL_H_
