#ifndef VLPG_SERVER_FOXGLOVE_FOXGLOVE_MESSAGES_H_
#define VLPG_SERVER_FOXGLOVE_FOXGLOVE_MESSAGES_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>

#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"

// Our stream payloads (README "API": what the mission service publishes) as Foxglove messages.
// Frames: "map" (the world frame of every pose), "base_link" (the robot), "camera" (images).
// Times are robot seconds. The inputs come from our own publishers; a missing field reads as
// 0 / empty rather than throwing.
namespace vlpg::server::foxglove {

inline constexpr const char* kMapFrame = "map";
inline constexpr const char* kRobotFrame = "base_link";
inline constexpr const char* kCameraFrame = "camera";

// Robot seconds as a foxglove time {sec, nsec} and as the Message Data timestamp, ns
// (negative or non-finite: 0).
nlohmann::json foxglove_time(double stamp_s);
std::uint64_t timestamp_ns(double stamp_s);

// {"x","y","theta"} of our payloads; nullopt when 'pose' is not such an object.
std::optional<Pose2> parse_pose(const nlohmann::json& pose);

// /map: 'map' as a foxglove.Grid of one int8 field "occupancy" (-1 unknown, 0..100 %).
nlohmann::json occupancy_grid(const OccupancyGrid& map, double stamp_s);
// /probability_map: our {"kind":"probability",...,"p_l"} as a foxglove.Grid of one uint8 field
// "p_l" (round(255 p_l)); the base64 bytes pass through unchanged.
nlohmann::json probability_grid(const nlohmann::json& probability_map, double stamp_s);

// /robot/pose, /robot/trail and /tf (map -> base_link) of the pose estimate.
nlohmann::json pose_in_frame(const Pose2& pose, double stamp_s);
nlohmann::json poses_in_frame(std::span<const Pose2> poses, double stamp_s);
nlohmann::json frame_transform(const Pose2& pose, double stamp_s);

// /camera/image and /camera/annotations of our frame payload (base64 JPEG, the detection box
// in pixels or null: then the annotations are empty, which clears the panel's box).
nlohmann::json compressed_image(const nlohmann::json& frame);
nlohmann::json image_annotations(const nlohmann::json& frame);

// /mission/events (vlpg.MissionEvent: 'goal' only when the event has one) and /mission/log
// (foxglove.Log) of a mission event payload 'event' published with 'seq'.
nlohmann::json mission_event(std::uint64_t seq, const nlohmann::json& event);
nlohmann::json mission_log(const nlohmann::json& event);

// Shared by the scene builders.
nlohmann::json foxglove_pose(double x, double y, double z, double yaw);
nlohmann::json rgba(double r, double g, double b, double a);

}  // namespace vlpg::server::foxglove

#endif  // VLPG_SERVER_FOXGLOVE_FOXGLOVE_MESSAGES_H_
