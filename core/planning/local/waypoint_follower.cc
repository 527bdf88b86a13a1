#include "core/planning/local/waypoint_follower.h"

#include <cmath>

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"
#include "core/planning/local/local_planner_error.h"

namespace vlpg {

WaypointFollower::WaypointFollower(std::vector<Pose2> waypoints,
                                   const WaypointFollowerOptions& options)
    : options_(validated(options)),
      progress_(std::move(waypoints), options_.progress),
      planner_(options_.planner) {}

bool WaypointFollower::at_goal(const Pose2& pose) const {
  const Pose2& goal = progress_.goal();
  return distance(pose, goal) <= options_.goal_tolerance_m &&
         std::abs(angle_difference(pose.theta, goal.theta)) <= options_.goal_heading_tolerance_rad;
}

void WaypointFollower::advance_waypoints(const Pose2& robot) {
  // A waypoint is done once the robot is near it or has passed it along the next leg.
  while (!progress_.at_last_waypoint()) {
    const std::size_t j = progress_.active();
    const Eigen::Vector2d w = progress_.waypoints()[j].translation();
    const Eigen::Vector2d leg = progress_.waypoints()[j + 1].translation() - w;
    const Eigen::Vector2d to_robot = robot.translation() - w;
    if (to_robot.norm() > options_.waypoint_switch_radius_m && to_robot.dot(leg) <= 0.0) break;
    progress_.set_active(j + 1);
  }
}

WaypointFollowerStep WaypointFollower::step(const UnicycleState& state, const DistanceField& field,
                                            std::span<const ProgressTerm* const> extra_terms) {
  if (!state.pose.is_finite() || !std::isfinite(state.v_mps) || !std::isfinite(state.w_radps)) {
    throw StateNotFinite(state);
  }
  advance_waypoints(state.pose);
  WaypointFollowerStep result;
  result.active_waypoint = progress_.active();
  if (at_goal(state.pose)) {
    result.goal_reached = true;
    planner_.reset();
    return result;
  }
  result.plan = planner_.plan(state, field, progress_, extra_terms);
  result.command = result.plan->command;
  return result;
}

}  // namespace vlpg
