#ifndef VLPG_CORE_PLANNING_LOCAL_WAYPOINT_FOLLOWER_H_
#define VLPG_CORE_PLANNING_LOCAL_WAYPOINT_FOLLOWER_H_

#include <span>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/distance_field.h"
#include "core/planning/local/local_planner.h"
#include "core/planning/local/progress_to_goal.h"
#include "core/planning/local/waypoint_follower_options.h"
#include "core/planning/local/waypoint_follower_step.h"

namespace vlpg {

// Follows a global planner's waypoints (e.g. Theta*'s) to a goal pose, final heading included,
// with the MPEPC local planner: one step() per control cycle. The last waypoint is the goal;
// the headings of the others are ignored.
class WaypointFollower {
 public:
  // Throws std::invalid_argument if 'waypoints' is empty or non-finite or an option is invalid.
  WaypointFollower(std::vector<Pose2> waypoints, const WaypointFollowerOptions& options);

  // Advances the active waypoint past those 'state' has reached (near or passed along the next
  // leg, and standing on it or in line of sight of the next one), then plans one cycle with
  // 'extra_terms' added to the progress term. Throws StateNotFinite for a non-finite state.
  WaypointFollowerStep step(const UnicycleState& state, const DistanceField& field,
                            std::span<const ProgressTerm* const> extra_terms = {});

  // Whether 'pose' is within the goal's position and heading tolerances.
  bool at_goal(const Pose2& pose) const;
  const ProgressToGoal& progress() const { return progress_; }

 private:
  void advance_waypoints(const Pose2& robot, const DistanceField& field);
  // Whether the straight line from 'from' to 'to' keeps the clearance line_of_sight_sigmas asks
  // for, or, where an end has less, that end's own clearance (the robot may already stand in a
  // narrow door).
  bool in_line_of_sight(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                        const DistanceField& field) const;

  WaypointFollowerOptions options_;
  ProgressToGoal progress_;
  LocalPlanner planner_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_WAYPOINT_FOLLOWER_H_
