#ifndef VLPG_CORE_PLANNING_LOCAL_WAYPOINT_FOLLOWER_STEP_H_
#define VLPG_CORE_PLANNING_LOCAL_WAYPOINT_FOLLOWER_STEP_H_

#include <cstddef>
#include <optional>

#include "core/planning/local/local_planner_result.h"
#include "core/planning/unicycle_command.h"

namespace vlpg {

// The outcome of one control cycle of the waypoint follower.
struct WaypointFollowerStep {
  bool goal_reached = false;        // Within both goal tolerances; 'command' is a stop.
  UnicycleCommand command;          // What to execute for this cycle.
  std::size_t active_waypoint = 0;  // Index of the waypoint being followed.
  std::optional<LocalPlannerResult>
      plan;  // The local plan behind 'command', unless the goal is reached.
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_WAYPOINT_FOLLOWER_STEP_H_
