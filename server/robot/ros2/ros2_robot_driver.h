#ifndef VLPG_SERVER_ROBOT_ROS2_ROS2_ROBOT_DRIVER_H_
#define VLPG_SERVER_ROBOT_ROS2_ROS2_ROBOT_DRIVER_H_

#include <chrono>
#include <cstdint>
#include <memory>

#include "server/robot/robot_driver.h"
#include "server/robot/ros2/ros2_link.h"
#include "server/robot/ros2/ros2_robot.h"

namespace vlpg::server::robot::ros2 {

// `serve --robot ros2`: missions drive the robot behind foxglove_bridge. The control cycle
// runs on its odometry, as with the robot link; a mission cannot run while a required topic is
// missing or of the wrong type, odometry stops or the map -> odom transform goes stale, and
// one running aborts with that reason.
class Ros2RobotDriver final : public RobotDriver {
 public:
  // 'link', 'fallback_map' and 'options' must outlive this. 'detections' (may be null): the
  // service's detector on the robot's frames.
  Ros2RobotDriver(Ros2Link& link, const OccupancyGrid& fallback_map,
                  std::shared_ptr<DetectionWorker> detections, const Ros2Options& options,
                  std::chrono::milliseconds max_wait = std::chrono::milliseconds(500));

  const char* mode() const override { return "ros2"; }
  Robot& robot() override { return robot_; }
  Ros2Robot& ros2_robot() { return robot_; }
  // The link's problem, or that nothing could detect: no detector and no detections topic.
  std::optional<std::string> unavailable_reason() const override;
  std::uint64_t session() const override { return robot_.snapshot().session; }
  bool cycle() override;
  void interrupt() override { link_.interrupt(); }
  std::optional<cv::Mat> take_frame() override;
  std::optional<cv::Mat> latest_frame() override;
  std::optional<Pose2> true_pose() const override { return std::nullopt; }

 private:
  Ros2Link& link_;
  bool can_detect_;
  std::shared_ptr<DetectionWorker> detections_;  // Before robot_, which points to it.
  Ros2Robot robot_;
  std::chrono::milliseconds max_wait_;
  std::uint64_t frames_taken_ = 0;
};

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_ROS2_ROBOT_DRIVER_H_
