#ifndef VLPG_CORE_NAV_EXPLORATION_PROGRESS_H_
#define VLPG_CORE_NAV_EXPLORATION_PROGRESS_H_

#include <cstdint>

namespace vlpg {

// A snapshot of a running exploration, for progress display.
struct ExplorationProgress {
  double explored_m2 = 0.0;    // Known free area of the robot's map, m^2.
  std::int64_t nodes = 0;      // VLPG nodes inserted so far.
  std::int64_t frontiers = 0;  // Frontiers found at the last goal selection.
  double seen_fraction = 0.0;  // Free cells the camera saw / free cells connected to the robot.
  double robot_time_s = 0.0;   // Robot time since the start, s.
  double wall_s = 0.0;         // Wall time since the start, s.
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_EXPLORATION_PROGRESS_H_
