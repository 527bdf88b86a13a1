#ifndef VLPG_CORE_PLANNING_LOCAL_WAYPOINT_FOLLOWER_OPTIONS_H_
#define VLPG_CORE_PLANNING_LOCAL_WAYPOINT_FOLLOWER_OPTIONS_H_

#include "core/planning/local/local_planner_options.h"
#include "core/planning/local/progress_to_goal_options.h"

namespace vlpg {

// How global-planner waypoints are followed to a goal pose with the local planner.
struct WaypointFollowerOptions {
  double waypoint_switch_radius_m =
      0.5;                        // The next waypoint becomes active within this distance, m.
  double goal_tolerance_m = 0.1;  // The goal is reached within this distance, m.
  double goal_heading_tolerance_rad = 0.1;  // ... and within this heading error, rad.
  // A waypoint is passed only when the robot stands on it (within goal_tolerance_m) or sees the
  // next one along a straight line that keeps this many of the local planner's pose sigmas
  // (planner.collision.pose_sigma_m) of clearance beyond its radius: so a corner waypoint is
  // not dropped while the wall it turns around still stands between the robot and the next.
  double line_of_sight_sigmas = 2.0;  // >= 0.
  ProgressToGoalOptions progress;     // The navigation distance behind J_progress.
  LocalPlannerOptions planner;        // The MPEPC local planner.

  // Throws std::invalid_argument naming the field that is not positive and finite, or the
  // field at fault in a part.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_WAYPOINT_FOLLOWER_OPTIONS_H_
