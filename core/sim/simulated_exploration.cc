#include "core/sim/simulated_exploration.h"

namespace vlpg {

SimulatedExplorationResult run_exploration(ExplorationController& controller,
                                           SimulatedRobot& robot) {
  SimulatedExplorationResult r;
  const std::int64_t collisions_before = robot.collisions();
  r.true_trajectory.push_back(robot.true_pose());
  while (controller.tick()) {
    const Pose2 before = robot.true_pose();
    robot.step();
    r.driven_m += distance(before, robot.true_pose());
    r.true_trajectory.push_back(robot.true_pose());
  }
  static_cast<ExplorationResult&>(r) = controller.result();
  r.collisions = robot.collisions() - collisions_before;
  return r;
}

}  // namespace vlpg
