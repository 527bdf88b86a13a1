#ifndef VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_OPTIONS_H_
#define VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_OPTIONS_H_

#include "core/planning/local/action_cost_options.h"
#include "core/planning/local/collision_probability_options.h"
#include "core/planning/local/graceful_control_options.h"
#include "core/planning/local/mpepc_optimizer_options.h"
#include "core/planning/local/rollout_options.h"
#include "core/planning/unicycle_limits.h"

namespace vlpg {

// Everything the MPEPC local planner (paper Sec. II-D) is configured by.
struct LocalPlannerOptions {
  UnicycleLimits limits;                  // Robot kinematics and footprint.
  GracefulControlOptions control;         // The control law the candidates are rolled out with.
  RolloutOptions rollout;                 // Period, horizon and the N segments of the cost.
  CollisionProbabilityOptions collision;  // Pose uncertainty behind p_s_i.
  ActionCostOptions action;               // Weights of J_action.
  MpepcOptimizerOptions optimizer;        // The NLopt search over (r, theta, delta, v_max).
  double collision_cost =
      5.0;  // J_collision of a segment, weighted by (1 - p_s_i), m (cost units).

  // Validates every part; throws std::invalid_argument naming the field at fault.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_OPTIONS_H_
