#ifndef VLPG_SERVER_ROBOT_ROS2_TF_BUFFER_H_
#define VLPG_SERVER_ROBOT_ROS2_TF_BUFFER_H_

#include <map>
#include <optional>
#include <string>

#include "core/geometry/pose2.h"
#include "server/robot/ros2/ros2_messages.h"

namespace vlpg::server::robot::ros2 {

// A transform looked up through the tree, projected onto the ground plane.
struct PlanarTransform {
  Pose2 pose;             // The source frame's origin in the target frame.
  double stamp_s = 0.0;   // The oldest stamp along the chain, dynamic transforms only.
  bool is_static = true;  // Every link of the chain came from /tf_static.
};

// The latest transform of every frame from /tf and /tf_static (tf2's tree without its history:
// the service asks for the newest chain only). Not thread-safe.
class TfBuffer {
 public:
  // Stores 'message''s transforms; 'is_static' for /tf_static.
  void add(const TfMessage& message, bool is_static);
  // 'source' in 'target' by walking up from 'source' to 'target' (target must be an ancestor,
  // as map is of odom and odom of base_link); nullopt when the chain is broken.
  std::optional<PlanarTransform> lookup(const std::string& target, const std::string& source) const;
  void clear() { parents_.clear(); }

 private:
  struct Link {
    std::string parent;
    Pose2 pose;  // The child in the parent frame.
    double stamp_s = 0.0;
    bool is_static = false;
  };
  std::map<std::string, Link> parents_;  // By child frame.
};

// The yaw of 'q' about z (roll and pitch ignored: a ground robot).
double yaw_of(const Quaternion& q);
Pose2 planar_pose(const Pose& pose);

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_TF_BUFFER_H_
