#ifndef VLPG_SERVER_ROBOT_REMOTE_ROBOT_DRIVER_H_
#define VLPG_SERVER_ROBOT_REMOTE_ROBOT_DRIVER_H_

#include <chrono>
#include <cstdint>
#include <memory>

#include "server/robot/remote_robot.h"
#include "server/robot/robot_driver.h"
#include "server/robot/robot_link.h"

namespace vlpg::server::robot {

// A robot over the robot link: the control cycle runs on the robot's odometry (one tick per
// message, as a ROS controller runs on its odom topic), so the mission's clock is the robot's.
class RemoteRobotDriver final : public RobotDriver {
 public:
  // 'link' and 'fallback_map' must outlive this. 'detections' (may be null): the service's
  // detector on the frames of robots that send no boxes. 'max_wait': how long one cycle waits
  // for odometry before it returns without a new state.
  RemoteRobotDriver(RobotLink& link, const OccupancyGrid& fallback_map,
                    std::shared_ptr<DetectionWorker> detections = nullptr,
                    std::chrono::milliseconds max_wait = std::chrono::milliseconds(500));

  const char* mode() const override { return "remote"; }
  Robot& robot() override { return robot_; }
  std::optional<std::string> unavailable_reason() const override;
  std::uint64_t session() const override { return robot_.snapshot().session; }
  bool cycle() override;
  void interrupt() override { link_.interrupt(); }
  // The robot's newest JPEG frame, decoded; nothing when no new one arrived (or it did not
  // decode).
  std::optional<cv::Mat> take_frame() override;
  std::optional<cv::Mat> latest_frame() override;
  std::optional<Pose2> true_pose() const override;

 private:
  RobotLink& link_;
  std::shared_ptr<DetectionWorker> detections_;  // Before robot_, which points to it.
  RemoteRobot robot_;
  std::chrono::milliseconds max_wait_;
  std::uint64_t frames_taken_ = 0;
};

}  // namespace vlpg::server::robot

#endif  // VLPG_SERVER_ROBOT_REMOTE_ROBOT_DRIVER_H_
