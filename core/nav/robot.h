#ifndef VLPG_CORE_NAV_ROBOT_H_
#define VLPG_CORE_NAV_ROBOT_H_

#include <cstdint>
#include <optional>
#include <string_view>

#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/perception/camera_frame.h"
#include "core/perception/detection.h"
#include "core/planning/unicycle_command.h"
#include "core/planning/unicycle_state.h"

namespace vlpg {

// What a robot can be asked to do (docs/architecture.md, "The interfaces"): 'goal_pose' robots
// run their own navigation stack (Nav2-style NavigateToPose); 'cmd_vel' robots take velocity
// commands and the mission controller runs Theta* and the local planner itself.
struct RobotCapabilities {
  bool goal_pose = false;
  bool cmd_vel = true;
};

// The state of a goal given with Robot::navigate_to().
enum class NavigationStatus { kIdle, kActive, kSucceeded, kFailed };

// The last camera frame run through the detector for one object phrase.
struct RobotObservation {
  double stamp_s = 0.0;                // Robot time of the frame, s.
  Pose2 camera_pose;                   // Where the robot believed the camera was, map frame.
  std::optional<Detection> detection;  // The best box of the phrase, if any.
};

// The robot the mission controller drives: the in-process simulated robot or a remote robot
// over the robot link. Calls come from one thread (the controller's); implementations that are
// fed from other threads synchronize internally.
class Robot {
 public:
  Robot() = default;
  virtual ~Robot() = default;
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  virtual RobotCapabilities capabilities() const = 0;
  // Robot time, s (simulated time in evaluation, wall time on a real robot).
  virtual double now_s() const = 0;
  // The robot's own estimate of its pose and velocities, map frame.
  virtual UnicycleState state() const = 0;
  // The occupancy map the robot navigates in, and a counter that changes whenever it does.
  virtual const OccupancyGrid& occupancy() const = 0;
  virtual std::uint64_t occupancy_version() const = 0;
  // Runs the latest camera frame through the detector for 'object_phrase' (robots that send
  // their own boxes, and the simulator).
  virtual RobotObservation observe(std::string_view object_phrase) = 0;
  // The latest camera frame, or nullopt before the first one (or for a robot without a camera).
  virtual std::optional<CameraFrame> latest_frame() const = 0;
  // cmd_vel robots: the velocity to hold until the next command.
  virtual void command_velocity(const UnicycleCommand& command) = 0;
  // goal_pose robots: starts navigating to 'goal' (replacing any goal) ...
  virtual void navigate_to(const Pose2& goal) = 0;
  // ... and reports how that goal is going.
  virtual NavigationStatus navigation_status() const = 0;
  // Cancels any goal and brings the robot to rest.
  virtual void stop() = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_ROBOT_H_
