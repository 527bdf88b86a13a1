#ifndef VLPG_CORE_PLANNING_LOCAL_PROGRESS_TO_GOAL_H_
#define VLPG_CORE_PLANNING_LOCAL_PROGRESS_TO_GOAL_H_

#include <cstddef>
#include <string_view>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/planning/local/progress_term.h"
#include "core/planning/local/progress_to_goal_options.h"

namespace vlpg {

// J_progress of paper Sec. II-D: the decrease of a navigation distance to the goal over a
// segment (negative = progress). The distance follows the waypoints (e.g. Theta*'s) from the
// active one on: straight to the active waypoint plus the path length left after it; once a
// point has passed the active waypoint along the next leg, its distance to that leg plus the
// path left from its projection. At the last waypoint (the goal) the heading error enters as
// (heading_weight |dtheta| + lateral_weight |offset from the goal's heading line|)
// (1 - d / heading_radius) within heading_radius of it, so that it is approached head-on and the
// final heading is reached too while the distance stays monotone in d; farther out, facing away
// from the active waypoint costs alignment_weight per radian (fading in the same way), so that a
// turn towards the path pays off within one horizon.
class ProgressToGoal : public ProgressTerm {
 public:
  // Throws std::invalid_argument if 'waypoints' is empty or holds a non-finite pose.
  ProgressToGoal(std::vector<Pose2> waypoints, const ProgressToGoalOptions& options);

  std::string_view name() const override { return "progress_to_goal"; }
  double segment_cost(const Trajectory& trajectory, std::size_t begin,
                      std::size_t end) const override;

  // Navigation distance of 'pose' to the goal, m.
  double navigation_distance(const Pose2& pose) const;
  // Its heading-free part: the path length left from 'p' along the waypoints from the active
  // one on, m (what a stuck test measures progress by: a detour first leads away from the goal).
  double path_distance(const Eigen::Vector2d& p) const;

  const std::vector<Pose2>& waypoints() const { return waypoints_; }
  std::size_t active() const { return active_; }
  const Pose2& lookahead() const { return waypoints_[active_]; }
  const Pose2& goal() const { return waypoints_.back(); }
  bool at_last_waypoint() const { return active_ + 1 == waypoints_.size(); }
  // Makes waypoint 'index' (clamped to the last one) the active one.
  void set_active(std::size_t index);

 private:
  std::vector<Pose2> waypoints_;
  std::vector<double> remaining_m_;  // Path length from waypoint j to the goal.
  ProgressToGoalOptions options_;
  std::size_t active_ = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_PROGRESS_TO_GOAL_H_
