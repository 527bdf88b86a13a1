#include "core/nav/exploration_options.h"

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"

namespace vlpg {

WaypointFollowerOptions ExplorationOptions::default_follower() {
  WaypointFollowerOptions follower;
  follower.goal_tolerance_m = 0.25;
  follower.goal_heading_tolerance_rad = kPi;
  follower.planner.optimizer.global_max_evaluations = 60;
  follower.planner.optimizer.local_max_evaluations = 30;
  // Simulated exploration is bounded by the evaluation counts above (~0.7 ms a cycle), not by the
  // wall clock: with a 4 ms wall budget a loaded machine cut searches short, goals were given up
  // and exploration ended early (26 of 87 m^2 in one CI run). Evaluation-bound runs repeat exactly.
  follower.planner.optimizer.time_budget_s = 0.5;
  return follower;
}

void ExplorationOptions::validate() const {
  const OptionChecks checks("ExplorationOptions");
  checks.positive(node_period_s, "node_period_s");
  checks.positive(max_sim_time_s, "max_sim_time_s");
  checks.positive(sensor_range_m, "sensor_range_m");
  checks.positive(map_update_period_s, "map_update_period_s");
  checks.positive(replan_period_s, "replan_period_s");
  checks.positive(stuck_timeout_s, "stuck_timeout_s");
  checks.positive(blacklist_radius_m, "blacklist_radius_m");
  checks.positive(rotate_in_place_rad, "rotate_in_place_rad");
  checks.positive(rotate_gain_per_s, "rotate_gain_per_s");
  checks.positive(progress_period_s, "progress_period_s");
  limits.validate();
  robot.validate();
  camera.validate();
  frontier.validate();
  costmap.validate();
  search.validate();
  follower.validate();
  if (!costmap.unknown_is_obstacle) {
    checks.fail("costmap.unknown_is_obstacle",
                "must be true: the robot never drives into unseen space");
  }
}

}  // namespace vlpg
