#include "core/planning/local/waypoint_follower_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void WaypointFollowerOptions::validate() const {
  const OptionChecks checks("WaypointFollowerOptions");
  checks.positive(waypoint_switch_radius_m, "waypoint_switch_radius_m");
  checks.positive(goal_tolerance_m, "goal_tolerance_m");
  checks.positive(goal_heading_tolerance_rad, "goal_heading_tolerance_rad");
  checks.non_negative(line_of_sight_sigmas, "line_of_sight_sigmas");
  progress.validate();
  planner.validate();
}

}  // namespace vlpg
