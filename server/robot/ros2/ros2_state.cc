#include "server/robot/ros2/ros2_state.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/map/map_limits.h"

namespace vlpg::server::robot::ros2 {

vlpg::OccupancyGrid to_occupancy_grid(const OccupancyGridMessage& m) {
  const std::size_t cells = static_cast<std::size_t>(m.width) * m.height;
  if (m.data.size() != cells) {
    throw Ros2MessageError("map of " + std::to_string(m.width) + " x " + std::to_string(m.height) +
                           " cells carries " + std::to_string(m.data.size()) + " values");
  }
  if (const auto violation =
          check_map_limits(static_cast<int>(std::min<std::uint32_t>(m.width, 1u << 30)),
                           static_cast<int>(std::min<std::uint32_t>(m.height, 1u << 30)),
                           m.resolution, planar_pose(m.origin))) {
    throw Ros2MessageError("map refused: " + violation->message);
  }
  std::vector<std::int8_t> values(m.data.begin(), m.data.end());
  try {
    return vlpg::OccupancyGrid(static_cast<int>(m.width), static_cast<int>(m.height), m.resolution,
                               planar_pose(m.origin), std::move(values));
  } catch (const std::invalid_argument& e) {
    throw Ros2MessageError(std::string("map refused: ") + e.what());
  }
}

void Ros2State::reset(std::uint64_t session) {
  snapshot_.session = session;
  snapshot_.odometry_stamp_s.reset();
  snapshot_.state = {};
  snapshot_.pose_problem.reset();
  snapshot_.frame.reset();
  snapshot_.detection.reset();
  tf_.clear();
}

void Ros2State::on_odometry(const Odometry& m) {
  const Pose2 in_odom = planar_pose(m.pose);
  const std::string& frame = m.header.frame_id.empty() ? options_.odom_frame : m.header.frame_id;
  const double stamp = m.header.stamp.seconds();
  snapshot_.pose_problem.reset();
  Pose2 in_map = in_odom;
  if (frame != options_.map_frame) {
    const std::optional<PlanarTransform> t = tf_.lookup(options_.map_frame, frame);
    if (!t) {
      snapshot_.pose_problem = "no transform from " + options_.map_frame + " to " + frame + " on " +
                               options_.tf_topic + " (is a localizer running?)";
    } else {
      in_map = t->pose.compose(in_odom);
      if (!t->is_static && stamp - t->stamp_s > options_.tf_timeout_s) {
        std::ostringstream why;
        why.precision(3);
        why << "the transform " << options_.map_frame << " -> " << frame
            << " is stale: " << stamp - t->stamp_s
            << " s older than the odometry (ros2_tf_timeout_s " << options_.tf_timeout_s << ")";
        snapshot_.pose_problem = why.str();
      }
    }
  }
  snapshot_.odometry_stamp_s = stamp;
  snapshot_.state = {in_map, m.twist.linear.x, m.twist.angular.z};
  ++snapshot_.odometry_count;
}

void Ros2State::on_map(const OccupancyGridMessage& message) {
  snapshot_.map = std::make_shared<const vlpg::OccupancyGrid>(to_occupancy_grid(message));
  ++snapshot_.map_version;
}

void Ros2State::on_frame(RawFrame frame) {
  frame.camera_pose = snapshot_.state.pose;
  snapshot_.frame = std::make_shared<const RawFrame>(std::move(frame));
  ++snapshot_.frame_count;
}

void Ros2State::on_compressed_image(CompressedImage message) {
  RawFrame f;
  f.stamp_s = message.header.stamp.seconds();
  f.compressed = std::move(message);
  on_frame(std::move(f));
}

void Ros2State::on_image(Image message) {
  RawFrame f;
  f.stamp_s = message.header.stamp.seconds();
  f.image = std::move(message);
  on_frame(std::move(f));
}

void Ros2State::on_camera_info(const CameraInfo& message) {
  if (message.k[0] > 0.0 && std::isfinite(message.k[0])) snapshot_.focal_length_px = message.k[0];
}

void Ros2State::on_detection(const std::string& json) {
  RobotMessage message = parse_robot_message(json);
  auto* report = std::get_if<DetectionReport>(&message);
  if (!report) {
    throw RobotProtocolError("invalid_value", "expected a \"detection\" message", "op");
  }
  snapshot_.detection = std::move(*report);
}

}  // namespace vlpg::server::robot::ros2
