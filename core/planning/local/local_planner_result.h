#ifndef VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_RESULT_H_
#define VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_RESULT_H_

#include "core/geometry/pose2.h"
#include "core/planning/local/graceful_control_target.h"
#include "core/planning/local/mpepc_cost.h"
#include "core/planning/trajectory.h"
#include "core/planning/unicycle_command.h"

namespace vlpg {

// The outcome of one local-planner cycle: the best trajectory actually evaluated.
struct LocalPlannerResult {
  Trajectory trajectory;        // The best rollout; trajectory[0] holds the command.
  UnicycleCommand command;      // The first command of 'trajectory', to execute now.
  Pose2 target;                 // Its local target pose, map frame.
  EgocentricTarget egocentric;  // The same target as seen from the start pose.
  double v_max_mps = 0.0;       // Its speed bound.
  MpepcCost cost;               // Its expected cost.
  int evaluations = 0;          // Rollouts this cycle.
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_RESULT_H_
