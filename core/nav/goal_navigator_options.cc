#include "core/nav/goal_navigator_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

WaypointFollowerOptions GoalNavigatorOptions::default_follower() {
  WaypointFollowerOptions follower;
  follower.goal_tolerance_m = 0.15;
  follower.goal_heading_tolerance_rad = 0.15;
  follower.planner.optimizer.global_max_evaluations = 120;
  follower.planner.optimizer.local_max_evaluations = 60;
  follower.planner.optimizer.time_budget_s = 0.5;
  return follower;
}

void GoalNavigatorOptions::validate() const {
  const OptionChecks checks("GoalNavigatorOptions");
  checks.positive(replan_period_s, "replan_period_s");
  checks.positive(stuck_timeout_s, "stuck_timeout_s");
  checks.require(stuck_replans >= 0, "stuck_replans", stuck_replans, ">= 0");
  checks.positive(stuck_progress_m, "stuck_progress_m");
  checks.positive(stuck_progress_rad, "stuck_progress_rad");
  checks.positive(final_turn_gain_per_s, "final_turn_gain_per_s");
  checks.non_negative(start_search_radius_m, "start_search_radius_m");
  checks.non_negative(planning_margin_m, "planning_margin_m");
  checks.non_negative(map_update_period_s, "map_update_period_s");
  costmap.validate();
  global_planner.validate();
  follower.validate();
  rotation.validate();
}

}  // namespace vlpg
