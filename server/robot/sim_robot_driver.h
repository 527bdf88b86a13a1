#ifndef VLPG_SERVER_ROBOT_SIM_ROBOT_DRIVER_H_
#define VLPG_SERVER_ROBOT_SIM_ROBOT_DRIVER_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

#include "core/perception/detector.h"
#include "core/sim/simulated_robot.h"
#include "server/robot/robot_driver.h"

namespace vlpg::server::robot {

// The in-process simulated robot, stepped by the mission worker and paced to 'sim_rate'
// simulated seconds per wall second.
class SimRobotDriver final : public RobotDriver {
 public:
  // A 'frame_detector' detects in the painted frames (CLIP); null: the simulated detector.
  // Throws std::invalid_argument for bad options, a 'start' in collision or sim_rate <= 0.
  SimRobotDriver(World world, const Pose2& start, const SimulatedRobotOptions& options,
                 double sim_rate, std::shared_ptr<const Detector> frame_detector = nullptr);

  const char* mode() const override { return "sim"; }
  Robot& robot() override { return robot_; }
  std::optional<std::string> unavailable_reason() const override { return std::nullopt; }
  std::uint64_t session() const override { return 1; }
  bool cycle() override;
  void interrupt() override;
  void set_time_scale(double sim_rate) override;  // Throws std::invalid_argument for <= 0.
  std::optional<cv::Mat> take_frame() override { return robot_.render_frame(); }
  std::optional<cv::Mat> latest_frame() override { return robot_.render_frame(); }
  std::optional<Pose2> true_pose() const override { return robot_.true_pose(); }

 private:
  SimulatedRobot robot_;
  std::atomic<double> sim_rate_;
  std::chrono::steady_clock::time_point next_wall_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool interrupted_ = false;
};

}  // namespace vlpg::server::robot

#endif  // VLPG_SERVER_ROBOT_SIM_ROBOT_DRIVER_H_
