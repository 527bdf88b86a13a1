#include "core/nav/exploration_options.h"

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"

namespace vlpg {

GoalNavigatorOptions ExplorationOptions::default_navigation() {
  GoalNavigatorOptions n;
  n.replan_period_s = 2.0;
  n.stuck_replans = 0;
  n.planning_margin_m = 0.0;
  n.map_update_period_s = 1.0;
  n.fail_when_replan_fails = true;
  n.follower.goal_tolerance_m = 0.25;
  n.follower.goal_heading_tolerance_rad = kPi;
  n.follower.planner.optimizer.global_max_evaluations = 60;
  n.follower.planner.optimizer.local_max_evaluations = 30;
  // Simulated exploration is bounded by the evaluation counts above (~0.7 ms a cycle), not by the
  // wall clock: with a 4 ms wall budget a loaded machine cut searches short, goals were given up
  // and exploration ended early (26 of 87 m^2 in one CI run). Evaluation-bound runs repeat exactly.
  n.follower.planner.optimizer.time_budget_s = 0.5;
  n.rotation.max_turn_radps = n.follower.planner.limits.w_max_radps;
  n.rotation.min_distance_m = n.follower.goal_tolerance_m;
  return n;
}

void ExplorationOptions::validate() const {
  const OptionChecks checks("ExplorationOptions");
  checks.positive(node_period_s, "node_period_s");
  checks.positive(max_robot_time_s, "max_robot_time_s");
  checks.positive(blacklist_radius_m, "blacklist_radius_m");
  checks.positive(progress_period_s, "progress_period_s");
  frontier.validate();
  coverage.validate();
  navigation.validate();
  if (!navigation.costmap.unknown_is_obstacle) {
    checks.fail("navigation.costmap.unknown_is_obstacle",
                "must be true: the robot never drives into unseen space");
  }
}

}  // namespace vlpg
