#ifndef VLPG_SERVER_ROBOT_ROS2_ROS2_STATE_H_
#define VLPG_SERVER_ROBOT_ROS2_ROS2_STATE_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/map/occupancy_grid.h"
#include "core/planning/unicycle_state.h"
#include "server/robot/robot_protocol.h"
#include "server/robot/ros2/ros2_messages.h"
#include "server/robot/ros2/ros2_options.h"
#include "server/robot/ros2/tf_buffer.h"

namespace vlpg::server::robot::ros2 {

// A message that decoded but cannot be used (a map whose cells do not match its size, an image
// encoding the service does not read); the message names the values.
class Ros2MessageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The newest camera image as it came, decoded only when someone asks (Ros2Robot).
struct RawFrame {
  double stamp_s = 0.0;
  Pose2 camera_pose;  // The robot's map pose when the frame arrived.
  std::optional<CompressedImage> compressed;
  std::optional<Image> image;
};

// What the service knows of the ROS 2 robot, copied out under the link's lock.
struct Ros2Snapshot {
  std::uint64_t session = 0;  // 0: not connected; increases with every connection.
  std::optional<double> odometry_stamp_s;
  UnicycleState state;               // Map frame.
  std::uint64_t odometry_count = 0;  // Odometry messages of all sessions so far.
  // Why the map pose cannot be trusted (no or stale map -> odom transform), if it cannot.
  std::optional<std::string> pose_problem;
  std::shared_ptr<const OccupancyGrid> map;
  std::uint64_t map_version = 0;
  std::shared_ptr<const RawFrame> frame;
  std::uint64_t frame_count = 0;
  std::optional<double> focal_length_px;  // From camera_info's k[0], when it came.
  std::optional<DetectionReport> detection;
};

// Turns decoded ROS messages into the robot's state: odometry composed with TF into the map
// frame, OccupancyGrid into the planner's grid. Not thread-safe (Ros2Link holds it under lock).
class Ros2State {
 public:
  explicit Ros2State(const Ros2Options& options) : options_(options) {}

  // A new connection: what the last one said no longer holds, except counters and the map
  // (latched; the bridge resends it on subscription).
  void reset(std::uint64_t session);
  void disconnect() { snapshot_.session = 0; }
  void on_odometry(const Odometry& message);
  void on_tf(const TfMessage& message, bool is_static) { tf_.add(message, is_static); }
  // Throws Ros2MessageError for a grid the planner cannot use.
  void on_map(const OccupancyGridMessage& message);
  void on_compressed_image(CompressedImage message);
  void on_image(Image message);
  void on_camera_info(const CameraInfo& message);
  // 'json': the robot link's detection message. Throws RobotProtocolError.
  void on_detection(const std::string& json);

  const Ros2Snapshot& snapshot() const { return snapshot_; }

 private:
  void on_frame(RawFrame frame);

  const Ros2Options& options_;
  TfBuffer tf_;
  Ros2Snapshot snapshot_;
};

// 'message' as the planner's grid. Throws Ros2MessageError naming the fault.
vlpg::OccupancyGrid to_occupancy_grid(const OccupancyGridMessage& message);

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_ROS2_STATE_H_
