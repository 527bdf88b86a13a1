#ifndef VLPG_SERVER_ROBOT_ROS2_ROS2_MESSAGES_H_
#define VLPG_SERVER_ROBOT_ROS2_ROS2_MESSAGES_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

// The ROS 2 messages the service reads from and writes to a robot, field for field as their
// .msg definitions (ROS 2 Humble and later), in the order CDR lays them out. Byte fields
// (uint8[] / int8[]) are held as std::string.
namespace vlpg::server::robot::ros2 {

// The schemaName foxglove_bridge advertises for each type ("package/msg/Type").
inline constexpr const char* kOdometryType = "nav_msgs/msg/Odometry";
inline constexpr const char* kTfMessageType = "tf2_msgs/msg/TFMessage";
inline constexpr const char* kOccupancyGridType = "nav_msgs/msg/OccupancyGrid";
inline constexpr const char* kCompressedImageType = "sensor_msgs/msg/CompressedImage";
inline constexpr const char* kImageType = "sensor_msgs/msg/Image";
inline constexpr const char* kCameraInfoType = "sensor_msgs/msg/CameraInfo";
inline constexpr const char* kTwistType = "geometry_msgs/msg/Twist";
inline constexpr const char* kTwistStampedType = "geometry_msgs/msg/TwistStamped";
inline constexpr const char* kPoseStampedType = "geometry_msgs/msg/PoseStamped";
inline constexpr const char* kStringType = "std_msgs/msg/String";

struct Time {  // builtin_interfaces/Time.
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  double seconds() const { return sec + nanosec * 1e-9; }
};
struct Header {  // std_msgs/Header.
  Time stamp;
  std::string frame_id;
};
struct Vector3 {  // geometry_msgs/Vector3 and Point.
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};
struct Quaternion {  // geometry_msgs/Quaternion.
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};
struct Pose {  // geometry_msgs/Pose.
  Vector3 position;
  Quaternion orientation;
};
struct Twist {  // geometry_msgs/Twist.
  Vector3 linear;
  Vector3 angular;
};
struct TwistStamped {
  Header header;
  Twist twist;
};
struct PoseStamped {
  Header header;
  Pose pose;
};
struct Odometry {  // nav_msgs/Odometry; the covariances are read past, not kept.
  Header header;
  std::string child_frame_id;
  Pose pose;
  Twist twist;
};
struct TransformStamped {  // geometry_msgs/TransformStamped.
  Header header;
  std::string child_frame_id;
  Vector3 translation;
  Quaternion rotation;
};
struct TfMessage {  // tf2_msgs/TFMessage.
  std::vector<TransformStamped> transforms;
};
struct OccupancyGridMessage {  // nav_msgs/OccupancyGrid with its MapMetaData flattened.
  Header header;
  Time map_load_time;
  float resolution = 0.0F;  // m/cell.
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  Pose origin;
  std::string data;  // int8 cells, row-major from the origin: -1 unknown, 0..100.
};
struct CompressedImage {  // sensor_msgs/CompressedImage.
  Header header;
  std::string format;  // "jpeg", "png", "rgb8; jpeg compressed bgr8", ...
  std::string data;
};
struct Image {  // sensor_msgs/Image.
  Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string encoding;  // "rgb8", "bgr8", ...
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;  // Bytes per row.
  std::string data;
};
struct CameraInfo {  // sensor_msgs/CameraInfo, up to (not including) binning and roi.
  Header header;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string distortion_model;
  std::vector<double> d;
  std::array<double, 9> k{};  // Row-major 3x3 intrinsics: fx 0 cx / 0 fy cy / 0 0 1.
};
struct String {  // std_msgs/String.
  std::string data;
};

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_ROS2_MESSAGES_H_
