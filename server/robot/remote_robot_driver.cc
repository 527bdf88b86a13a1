#include "server/robot/remote_robot_driver.h"

#include <utility>

namespace vlpg::server::robot {

RemoteRobotDriver::RemoteRobotDriver(RobotLink& link, const OccupancyGrid& fallback_map,
                                     std::shared_ptr<DetectionWorker> detections,
                                     std::chrono::milliseconds max_wait)
    : link_(link),
      detections_(std::move(detections)),
      robot_(link, fallback_map, detections_.get()),
      max_wait_(max_wait) {
  robot_.refresh();
}

std::optional<std::string> RemoteRobotDriver::unavailable_reason() const {
  const RobotLinkStatus status = link_.status();
  if (!status.connected) return "no robot connected";
  if (status.odometry_age_s < 0.0) return "the robot has sent no odometry yet";
  if (!status.capabilities.cmd_vel && !status.capabilities.goal_pose) {
    return "the robot offers neither cmd_vel nor goal_pose";
  }
  return std::nullopt;
}

bool RemoteRobotDriver::cycle() {
  const std::uint64_t seen = robot_.snapshot().odometry_count;
  const bool fresh = link_.wait_for_odometry(seen, std::chrono::steady_clock::now() + max_wait_);
  robot_.refresh();
  return fresh;
}

std::optional<cv::Mat> RemoteRobotDriver::take_frame() {
  const RobotSnapshot& s = robot_.snapshot();
  if (!s.frame || s.frame_count == frames_taken_) return std::nullopt;
  frames_taken_ = s.frame_count;
  return latest_frame();
}

std::optional<cv::Mat> RemoteRobotDriver::latest_frame() {
  // Decoded once for the detector, the views and the stream alike.
  const std::optional<CameraFrame> frame = robot_.latest_frame();
  if (!frame || frame->sequence != robot_.snapshot().frame_count) return std::nullopt;
  return frame->bgr;
}

std::optional<Pose2> RemoteRobotDriver::true_pose() const {
  const RobotSnapshot& s = robot_.snapshot();
  return s.odometry ? s.odometry->ground_truth : std::nullopt;
}

}  // namespace vlpg::server::robot
