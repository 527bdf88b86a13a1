#ifndef VLPG_CORE_SIM_SIMULATED_EXPLORATION_H_
#define VLPG_CORE_SIM_SIMULATED_EXPLORATION_H_

#include <cstdint>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/nav/exploration_controller.h"
#include "core/nav/exploration_result.h"
#include "core/sim/simulated_robot.h"

namespace vlpg {

// An exploration of the simulated robot, with what only the simulator knows.
struct SimulatedExplorationResult : ExplorationResult {
  std::vector<Pose2> true_trajectory;  // True pose after every control period, from the start.
  double driven_m = 0.0;               // Path length of the true trajectory, m.
  std::int64_t collisions = 0;         // Steps that ended at a contact with the true map.
};

// Runs 'controller' (over 'robot') to its end in simulated time: a tick, then one control
// period of the robot, as fast as the CPU allows.
SimulatedExplorationResult run_exploration(ExplorationController& controller,
                                           SimulatedRobot& robot);

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_SIMULATED_EXPLORATION_H_
