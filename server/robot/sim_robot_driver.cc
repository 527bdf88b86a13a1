#include "server/robot/sim_robot_driver.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace vlpg::server::robot {

using SteadyClock = std::chrono::steady_clock;

namespace {

double validated_rate(double sim_rate) {
  if (!(std::isfinite(sim_rate) && sim_rate > 0.0)) {
    throw std::invalid_argument("sim_rate must be > 0, got " + std::to_string(sim_rate));
  }
  return sim_rate;
}

}  // namespace

SimRobotDriver::SimRobotDriver(World world, const Pose2& start,
                               const SimulatedRobotOptions& options, double sim_rate,
                               std::shared_ptr<const Detector> frame_detector)
    : robot_(std::move(world), start, options, std::move(frame_detector)),
      sim_rate_(validated_rate(sim_rate)),
      next_wall_(SteadyClock::now()) {}

bool SimRobotDriver::cycle() {
  robot_.step();
  const auto period = std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(robot_.control_period_s() / sim_rate_));
  next_wall_ += period;
  const SteadyClock::time_point now = SteadyClock::now();
  if (next_wall_ < now - std::chrono::seconds(1)) next_wall_ = now;  // Far behind: do not race.
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait_until(lock, next_wall_, [this] { return interrupted_; });
  interrupted_ = false;
  return true;
}

void SimRobotDriver::set_time_scale(double sim_rate) { sim_rate_ = validated_rate(sim_rate); }

void SimRobotDriver::interrupt() {
  const std::lock_guard<std::mutex> lock(mutex_);
  interrupted_ = true;
  wake_.notify_all();
}

}  // namespace vlpg::server::robot
