#include "core/planning/local/waypoint_follower.h"

#include <algorithm>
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

void WaypointFollower::advance_waypoints(const Pose2& robot, const DistanceField& field) {
  // A waypoint is done once the robot is near it or has passed it along the next leg, and can
  // head for the next one: it stands on it, or nothing blocks the straight line to the next.
  while (!progress_.at_last_waypoint()) {
    const std::size_t j = progress_.active();
    const Eigen::Vector2d w = progress_.waypoints()[j].translation();
    const Eigen::Vector2d next = progress_.waypoints()[j + 1].translation();
    const Eigen::Vector2d to_robot = robot.translation() - w;
    if (to_robot.norm() > options_.waypoint_switch_radius_m && to_robot.dot(next - w) <= 0.0) break;
    if (to_robot.norm() > options_.goal_tolerance_m &&
        !in_line_of_sight(robot.translation(), next, field)) {
      break;
    }
    progress_.set_active(j + 1);
  }
}

bool WaypointFollower::in_line_of_sight(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                        const DistanceField& field) const {
  const LocalPlannerOptions& planner = options_.planner;
  const double wanted =
      planner.limits.radius_m + options_.line_of_sight_sigmas * planner.collision.pose_sigma_m;
  // Half a cell of slack: the bilinear field can be that far below the true distance.
  const double slack = 0.5 * field.resolution();
  const double needed = std::min({wanted, field.interpolate(from), field.interpolate(to)}) - slack;
  const double length = (to - from).norm();
  const int samples = std::max(1, static_cast<int>(std::ceil(length / (0.5 * field.resolution()))));
  for (int i = 0; i <= samples; ++i) {
    const Eigen::Vector2d p = from + (to - from) * (static_cast<double>(i) / samples);
    if (field.interpolate(p) < needed) return false;
  }
  return true;
}

WaypointFollowerStep WaypointFollower::step(const UnicycleState& state, const DistanceField& field,
                                            std::span<const ProgressTerm* const> extra_terms) {
  if (!state.pose.is_finite() || !std::isfinite(state.v_mps) || !std::isfinite(state.w_radps)) {
    throw StateNotFinite(state);
  }
  advance_waypoints(state.pose, field);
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
