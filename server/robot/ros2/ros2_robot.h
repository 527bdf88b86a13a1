#ifndef VLPG_SERVER_ROBOT_ROS2_ROS2_ROBOT_H_
#define VLPG_SERVER_ROBOT_ROS2_ROS2_ROBOT_H_

#include <cstdint>
#include <optional>
#include <string>

#include "core/nav/robot.h"
#include "core/perception/camera_frame.h"
#include "server/robot/ros2/ros2_link.h"
#include "server/service/detection_worker.h"

namespace vlpg::server::robot::ros2 {

// A ROS 2 robot behind foxglove_bridge as the core Robot. As RemoteRobot, the mission worker
// calls refresh() once per control cycle and every call between sees that snapshot. Robot time
// is the stamps of its odometry. A ROS robot sends no boxes: observe() offers the newest camera
// frame to the service's detection worker and returns its newest result (the detector runs on
// the worker's thread, never in the control cycle), or, with a detections topic, reads what a
// node on the robot found. goal_pose robots get /goal_pose and arrive when they rest within
// goal_tolerance_m of it (a topic has no result to wait for).
class Ros2Robot final : public Robot {
 public:
  // 'link', 'fallback_map' (planned in until the robot's /map arrives) and 'detections' (may be
  // null: no detection without a detections topic) must outlive this.
  Ros2Robot(Ros2Link& link, const OccupancyGrid& fallback_map, DetectionWorker* detections,
            const Ros2Options& options);

  void refresh();
  const Ros2Snapshot& snapshot() const { return snapshot_; }
  // The newest camera frame, decoded once; nullopt before one arrived or when it cannot be.
  std::optional<CameraFrame> latest_frame() const;

  RobotCapabilities capabilities() const override { return capabilities_; }
  double now_s() const override { return snapshot_.odometry_stamp_s.value_or(0.0); }
  UnicycleState state() const override { return snapshot_.state; }
  const OccupancyGrid& occupancy() const override;
  std::uint64_t occupancy_version() const override { return snapshot_.map_version; }
  RobotObservation observe(std::string_view object_phrase) override;
  void command_velocity(const UnicycleCommand& command) override;
  void navigate_to(const Pose2& goal) override;
  NavigationStatus navigation_status() const override { return navigation_; }
  void stop() override;

 private:
  void update_navigation();

  Ros2Link& link_;
  const OccupancyGrid& fallback_map_;
  DetectionWorker* detections_;
  const Ros2Options& options_;
  Ros2Snapshot snapshot_;
  RobotCapabilities capabilities_;
  mutable std::optional<CameraFrame> decoded_;  // Of snapshot_.frame_count 'decoded_->sequence'.
  std::uint64_t target_session_ = 0;
  std::optional<std::string> target_;
  std::optional<Pose2> goal_;
  double goal_start_s_ = 0.0;
  NavigationStatus navigation_ = NavigationStatus::kIdle;
  bool stopped_ = false;
};

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_ROS2_ROBOT_H_
