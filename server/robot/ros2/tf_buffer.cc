#include "server/robot/ros2/tf_buffer.h"

#include <algorithm>
#include <cmath>

namespace vlpg::server::robot::ros2 {
namespace {

// Frames named with a leading slash ("/odom", ROS 1 style) are the same frame in tf2.
std::string frame_name(const std::string& frame) {
  return !frame.empty() && frame.front() == '/' ? frame.substr(1) : frame;
}

constexpr int kMaxDepth = 64;  // Deeper than any robot's tree; stops a cycle.

}  // namespace

double yaw_of(const Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Pose2 planar_pose(const Pose& pose) {
  return {pose.position.x, pose.position.y, yaw_of(pose.orientation)};
}

void TfBuffer::add(const TfMessage& message, bool is_static) {
  for (const TransformStamped& t : message.transforms) {
    Link& link = parents_[frame_name(t.child_frame_id)];
    link.parent = frame_name(t.header.frame_id);
    link.pose = {t.translation.x, t.translation.y, yaw_of(t.rotation)};
    link.stamp_s = t.header.stamp.seconds();
    link.is_static = is_static;
  }
}

std::optional<PlanarTransform> TfBuffer::lookup(const std::string& target,
                                                const std::string& source) const {
  const std::string goal = frame_name(target);
  std::string frame = frame_name(source);
  PlanarTransform out;
  out.stamp_s = INFINITY;
  for (int depth = 0; frame != goal; ++depth) {
    const auto it = parents_.find(frame);
    if (it == parents_.end() || depth == kMaxDepth) return std::nullopt;
    out.pose = it->second.pose.compose(out.pose);
    if (!it->second.is_static) {
      out.is_static = false;
      out.stamp_s = std::min(out.stamp_s, it->second.stamp_s);
    }
    frame = it->second.parent;
  }
  if (out.is_static) out.stamp_s = 0.0;
  return out;
}

}  // namespace vlpg::server::robot::ros2
