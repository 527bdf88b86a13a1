#ifndef VLPG_SERVER_ROBOT_REMOTE_ROBOT_H_
#define VLPG_SERVER_ROBOT_REMOTE_ROBOT_H_

#include <cstdint>
#include <optional>
#include <string>

#include "core/nav/robot.h"
#include "server/robot/robot_link.h"
#include "server/service/detection_worker.h"

namespace vlpg::server::robot {

// A robot over the robot link behind the core Robot interface. The mission worker calls
// refresh() once per control cycle; between refreshes every call sees the same snapshot, so the
// map the planner holds a reference to stays put. Robot time is the robot's clock (the stamps
// of its odometry), so the controller's timeouts hold whatever rate the robot runs at.
class RemoteRobot final : public Robot {
 public:
  // 'fallback_map': the map to plan in until the robot sends one; must outlive this.
  // 'detections': the service's detector on the robot's frames, for robots whose hello does not
  // offer "detections" (null: the robot's reports only); must outlive this.
  RemoteRobot(RobotLink& link, const OccupancyGrid& fallback_map,
              DetectionWorker* detections = nullptr);

  // Takes the link's latest snapshot. A new session resends the detection target.
  void refresh();
  const RobotSnapshot& snapshot() const { return snapshot_; }

  RobotCapabilities capabilities() const override { return snapshot_.capabilities; }
  double now_s() const override;
  UnicycleState state() const override;
  const OccupancyGrid& occupancy() const override;
  std::uint64_t occupancy_version() const override { return snapshot_.map_version; }
  // A robot that sends its own boxes: its latest detection report for 'object_phrase'; asks
  // the robot to detect that phrase (and reports nothing) when its reports are for another.
  // Otherwise the newest result of the detection worker, which is offered the newest frame;
  // neither waits for the detector.
  RobotObservation observe(std::string_view object_phrase) override;
  // The robot's newest JPEG frame, decoded once, with the camera pose the robot sent with it
  // (else the odometry pose of the snapshot). A frame that does not decode is counted and
  // leaves the last good one.
  std::optional<CameraFrame> latest_frame() const override;
  void command_velocity(const UnicycleCommand& command) override;
  void navigate_to(const Pose2& goal) override;
  NavigationStatus navigation_status() const override;
  void stop() override;

 private:
  RobotObservation reported(std::string_view object_phrase);

  RobotLink& link_;
  const OccupancyGrid& fallback_map_;
  DetectionWorker* detections_;
  RobotSnapshot snapshot_;
  std::uint64_t target_session_ = 0;  // The session 'target_' was sent to.
  std::optional<std::string> target_;
  std::uint64_t goal_id_ = 0;
  bool stopped_ = false;  // A stop was sent and nothing moved the robot since.
  // latest_frame()'s decoded frame and the snapshot frame count it was decoded from.
  mutable std::optional<CameraFrame> frame_;
  mutable std::uint64_t frame_count_ = 0;
};

}  // namespace vlpg::server::robot

#endif  // VLPG_SERVER_ROBOT_REMOTE_ROBOT_H_
