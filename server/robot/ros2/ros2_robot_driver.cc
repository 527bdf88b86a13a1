#include "server/robot/ros2/ros2_robot_driver.h"

#include <utility>

namespace vlpg::server::robot::ros2 {

Ros2RobotDriver::Ros2RobotDriver(Ros2Link& link, const OccupancyGrid& fallback_map,
                                 std::shared_ptr<DetectionWorker> detections,
                                 const Ros2Options& options, std::chrono::milliseconds max_wait)
    : link_(link),
      can_detect_(detections != nullptr || !options.detections_topic.empty()),
      detections_(std::move(detections)),
      robot_(link, fallback_map, detections_.get(), options),
      max_wait_(max_wait) {
  robot_.refresh();
}

std::optional<std::string> Ros2RobotDriver::unavailable_reason() const {
  if (!can_detect_) {
    return "nothing detects objects for this ROS 2 robot: set ros2_detections_topic";
  }
  return link_.problem();
}

bool Ros2RobotDriver::cycle() {
  const std::uint64_t seen = robot_.snapshot().odometry_count;
  const bool fresh = link_.wait_for_odometry(seen, std::chrono::steady_clock::now() + max_wait_);
  robot_.refresh();
  return fresh;
}

std::optional<cv::Mat> Ros2RobotDriver::take_frame() {
  const std::optional<CameraFrame> frame = robot_.latest_frame();
  if (!frame || frame->sequence == frames_taken_) return std::nullopt;
  frames_taken_ = frame->sequence;
  return frame->bgr;
}

std::optional<cv::Mat> Ros2RobotDriver::latest_frame() {
  const std::optional<CameraFrame> frame = robot_.latest_frame();
  if (!frame || frame->bgr.empty()) return std::nullopt;
  return frame->bgr;
}

}  // namespace vlpg::server::robot::ros2
