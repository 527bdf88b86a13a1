#ifndef VLPG_SERVER_ROBOT_ROS2_ROS2_CODEC_H_
#define VLPG_SERVER_ROBOT_ROS2_ROS2_CODEC_H_

#include <string>
#include <string_view>

#include "server/robot/ros2/cdr_reader.h"
#include "server/robot/ros2/ros2_messages.h"

// CDR decoding of the messages the service subscribes to and encoding of those it publishes.
// Every decoder throws CdrError for a payload that does not hold its type.
namespace vlpg::server::robot::ros2 {

Odometry decode_odometry(std::string_view cdr);
TfMessage decode_tf_message(std::string_view cdr);
OccupancyGridMessage decode_occupancy_grid(std::string_view cdr);
CompressedImage decode_compressed_image(std::string_view cdr);
Image decode_image(std::string_view cdr);
CameraInfo decode_camera_info(std::string_view cdr);
Twist decode_twist(std::string_view cdr);
TwistStamped decode_twist_stamped(std::string_view cdr);
PoseStamped decode_pose_stamped(std::string_view cdr);
String decode_string(std::string_view cdr);

std::string encode(const Twist& message);
std::string encode(const TwistStamped& message);
std::string encode(const PoseStamped& message);
std::string encode(const String& message);

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_ROS2_CODEC_H_
