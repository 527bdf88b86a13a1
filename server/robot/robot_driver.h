#ifndef VLPG_SERVER_ROBOT_ROBOT_DRIVER_H_
#define VLPG_SERVER_ROBOT_ROBOT_DRIVER_H_

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "core/geometry/pose2.h"
#include "core/nav/robot.h"

namespace vlpg::server::robot {

// What the mission service needs of a robot beyond the core Robot interface: the control
// cycle's clock, whether a mission can run, the frames to stream and, in simulation, the truth.
// The in-process simulator (SimRobotDriver) and the robot link (RemoteRobotDriver) implement
// it. All calls come from the mission worker, except interrupt() and available_reason().
class RobotDriver {
 public:
  RobotDriver() = default;
  virtual ~RobotDriver() = default;
  RobotDriver(const RobotDriver&) = delete;
  RobotDriver& operator=(const RobotDriver&) = delete;

  virtual const char* mode() const = 0;  // "sim" or "remote".
  virtual Robot& robot() = 0;
  // Why no mission can start now ("no robot connected"), or nullopt when one can.
  virtual std::optional<std::string> unavailable_reason() const = 0;
  // The robot connection robot() stands for; changes when a remote robot reconnects.
  virtual std::uint64_t session() const = 0;
  // Ends a control cycle and waits for the next: the simulator executes the last command for
  // one period and sleeps until it is due in wall time; a remote robot is waited for until its
  // next odometry. Returns whether robot() has a new state. interrupt() ends a wait early.
  virtual bool cycle() = 0;
  virtual void interrupt() = 0;
  // Simulated robots: how many robot seconds cycle() paces to per wall second from now on
  // (> 0). A real robot's time is the world's: it ignores this.
  virtual void set_time_scale(double /*robot_seconds_per_wall_second*/) {}
  // A new camera frame to stream (8-bit BGR), if there is one since the last call.
  virtual std::optional<cv::Mat> take_frame() = 0;
  // The newest camera frame whether or not take_frame() returned it already (the frame a
  // mission ends on), if the robot sent any.
  virtual std::optional<cv::Mat> latest_frame() = 0;
  // The true pose: simulation only (the in-process robot, or a simulated remote one that
  // reports it).
  virtual std::optional<Pose2> true_pose() const = 0;
};

}  // namespace vlpg::server::robot

#endif  // VLPG_SERVER_ROBOT_ROBOT_DRIVER_H_
