#ifndef VLPG_CORE_NAV_GOAL_NAVIGATOR_OPTIONS_H_
#define VLPG_CORE_NAV_GOAL_NAVIGATOR_OPTIONS_H_

#include "core/nav/rotation_shim.h"
#include "core/planning/costmap.h"
#include "core/planning/global/grid_search_options.h"
#include "core/planning/local/waypoint_follower_options.h"

namespace vlpg {

// How GoalNavigator drives a cmd_vel robot to a goal pose. The defaults are the missions'.
struct GoalNavigatorOptions {
  double replan_period_s = 3.0;    // Theta* re-run to the current goal this often, s, > 0.
  double stuck_timeout_s = 10.0;   // No progress for this long: replan, or fail, s, > 0.
  int stuck_replans = 2;           // New paths tried when stuck before the goal fails, >= 0.
  double stuck_progress_m = 0.25;  // Getting this much closer to the goal is progress, m, > 0.
  // In the final turn, this much less heading error is progress, rad, > 0.
  double stuck_progress_rad = 0.2;
  // The final turn (at the goal position, facing away) runs at this rate per radian of heading
  // error, 1/s, > 0, capped at the rotation shim's max_turn_radps.
  double final_turn_gain_per_s = 2.0;
  double start_search_radius_m = 0.5;  // Plans start from a free cell this near when needed, m.
  // Theta*'s lethal radius is the robot's plus this, m, >= 0: gaps the local planner would only
  // squeeze through under its collision probability are planned around instead.
  double planning_margin_m = 0.1;
  // A changed robot map is rebuilt into the costmap at most this often, s, >= 0 (0: on every
  // change); plans always rebuild a changed map first.
  double map_update_period_s = 0.0;
  // A periodic replan that finds no path fails the goal (exploration gives it up); else the last
  // path is kept (a mission's viewpoint may sit in a gap the new map closed for a moment).
  bool fail_when_replan_fails = false;

  CostmapOptions costmap;            // Planning costmap of the robot's map (unknown lethal).
  GridSearchOptions global_planner;  // Theta*.
  WaypointFollowerOptions follower = default_follower();  // Local planner and goal tolerances.
  RotationShimOptions rotation;  // Turn in place when facing away from the path.

  // The missions' follower: 0.15 m / 0.15 rad goal tolerances and a local-planner search bounded
  // by evaluation counts (120 + 60 rollouts), not the wall clock, so runs repeat.
  static WaypointFollowerOptions default_follower();
  // Throws std::invalid_argument naming the first field (or part) out of range.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_GOAL_NAVIGATOR_OPTIONS_H_
