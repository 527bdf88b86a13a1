#include "core/nav/goal_navigator.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/geometry/angle.h"
#include "core/geometry/pose2_format.h"
#include "core/nav/rotation_shim.h"
#include "core/options/option_checks.h"
#include "core/planning/global/planner_error.h"
#include "core/planning/global/theta_star.h"

namespace vlpg {

GoalNavigator::GoalNavigator(Robot& robot, const GoalNavigatorOptions& options)
    : robot_(robot), options_(validated(options)) {}

bool GoalNavigator::start(const Pose2& goal) {
  return start(goal, options_.follower.goal_heading_tolerance_rad);
}

bool GoalNavigator::start(const Pose2& goal, double heading_tolerance_rad) {
  goal_ = goal;
  heading_tolerance_rad_ = heading_tolerance_rad;
  path_.clear();
  follower_.reset();
  turning_ = false;
  failure_ = GoalFailure::kNone;
  reason_.clear();
  stuck_replans_ = 0;
  const Pose2 robot = robot_.state().pose;
  if (robot_.capabilities().cmd_vel) {
    if (!plan_path(robot)) {
      status_ = GoalStatus::kFailed;
      failure_ = GoalFailure::kNoPath;
      return false;
    }
  } else {
    robot_.navigate_to(goal);
  }
  best_distance_m_ = distance_to_goal(robot);
  progress_position_ = robot.translation();
  best_heading_error_rad_ = std::abs(angle_difference(robot.theta, goal.theta));
  progress_time_s_ = robot_.now_s();
  status_ = GoalStatus::kActive;
  return true;
}

void GoalNavigator::clear() {
  goal_.reset();
  follower_.reset();
  turning_ = false;
  status_ = GoalStatus::kIdle;
}

GoalNavigatorStep GoalNavigator::tick(const UnicycleState& state) {
  if (status_ != GoalStatus::kActive) return {status_, false};
  return robot_.capabilities().cmd_vel ? tick_cmd_vel(state) : tick_goal_pose();
}

GoalNavigatorStep GoalNavigator::tick_goal_pose() {
  const NavigationStatus status = robot_.navigation_status();
  if (status == NavigationStatus::kSucceeded) status_ = GoalStatus::kReached;
  if (status == NavigationStatus::kFailed) {
    return fail(GoalFailure::kRobotFailed,
                "the robot's navigation did not reach " + to_string(*goal_));
  }
  return {status_, false};
}

GoalNavigatorStep GoalNavigator::tick_cmd_vel(const UnicycleState& state) {
  refresh_maps(false);
  const WaypointFollowerOptions& f = options_.follower;
  const double to_goal = distance(state.pose, *goal_);
  const double heading_error = angle_difference(state.pose.theta, goal_->theta);
  if (to_goal <= f.goal_tolerance_m && std::abs(heading_error) <= heading_tolerance_rad_) {
    status_ = GoalStatus::kReached;
    turning_ = false;
    return {status_, false};
  }
  // The turn starts at the goal tolerance and ends only beyond twice it, so odometry noise on a
  // turn in place does not flip the robot back to the follower.
  const bool was_turning = turning_;
  turning_ = to_goal <= f.goal_tolerance_m || (turning_ && to_goal <= 2.0 * f.goal_tolerance_m);
  const double now = robot_.now_s();
  if (turning_ && !was_turning) {
    best_heading_error_rad_ = std::abs(heading_error);
    progress_time_s_ = now;  // The turn gets the whole stuck timeout.
  }
  GoalNavigatorStep step{GoalStatus::kActive, false};
  if (!note_progress(state, heading_error) && now - progress_time_s_ > options_.stuck_timeout_s) {
    if (turning_) {
      return fail(GoalFailure::kCannotTurn,
                  "at the position of " + to_string(*goal_) + " the robot did not turn to its " +
                      "heading: " + std::to_string(std::lround(rad_to_deg(heading_error))) +
                      " deg off after " + std::to_string(std::lround(options_.stuck_timeout_s)) +
                      " s");
    }
    if (stuck_replans_ >= options_.stuck_replans || !plan_path(state.pose)) {
      return fail(GoalFailure::kStuck, "no progress towards " + to_string(*goal_));
    }
    ++stuck_replans_;
    progress_time_s_ = now;
    step.stuck_replanned = true;
  } else if (!turning_ && now >= next_replan_s_) {
    // A failed replan keeps the last path unless the caller would rather give the goal up.
    if (!plan_path(state.pose) && options_.fail_when_replan_fails) {
      return fail(GoalFailure::kNoPath, reason_);
    }
  }
  if (turning_) return final_turn(heading_error);
  const WaypointFollowerStep follow = follower_->step(state, *field_);
  robot_.command_velocity(rotate_towards(state.pose,
                                         follower_->progress().lookahead().translation(),
                                         follow.command, options_.rotation));
  return step;
}

GoalNavigatorStep GoalNavigator::final_turn(double heading_error) {
  const double w = std::min(options_.rotation.max_turn_radps,
                            options_.final_turn_gain_per_s * std::abs(heading_error));
  robot_.command_velocity({0.0, std::copysign(w, heading_error)});
  return {GoalStatus::kActive, false};
}

bool GoalNavigator::note_progress(const UnicycleState& state, double heading_error) {
  bool progressed = false;
  const double to_goal = distance_to_goal(state.pose);
  // A new path that doubles back past a robot standing still shortens its path distance as the
  // follower skips the waypoints near it: only a robot that also moved has made progress.
  const double moved = (state.pose.translation() - progress_position_).norm();
  if (to_goal < best_distance_m_ - options_.stuck_progress_m &&
      moved >= 0.5 * options_.stuck_progress_m) {
    best_distance_m_ = to_goal;
    progress_position_ = state.pose.translation();
    progressed = true;
  }
  if (turning_ && std::abs(heading_error) < best_heading_error_rad_ - options_.stuck_progress_rad) {
    best_heading_error_rad_ = std::abs(heading_error);
    progressed = true;
  }
  if (progressed) progress_time_s_ = robot_.now_s();
  return progressed;
}

double GoalNavigator::distance_to_goal(const Pose2& pose) const {
  // Along the path: the straight line to a goal behind a wall grows while the robot drives the
  // detour around it (a viewpoint north of a kitchen island, reached by the south).
  return follower_ ? follower_->progress().path_distance(pose.translation())
                   : distance(pose, *goal_);
}

GoalNavigatorStep GoalNavigator::fail(GoalFailure failure, const std::string& reason) {
  status_ = GoalStatus::kFailed;
  failure_ = failure;
  reason_ = reason;
  turning_ = false;
  return {status_, false};
}

bool GoalNavigator::plan_path(const Pose2& robot) {
  refresh_maps(true);
  next_replan_s_ = robot_.now_s() + options_.replan_period_s;
  const std::optional<Pose2> from = nearest_free(robot);
  if (!from) {
    reason_ = "no free cell near the robot";
    return false;
  }
  // A goal inside the planning margin is moved to the nearest free cell; the follower still
  // ends at the goal itself, where the local planner's own collision test decides.
  const std::optional<Pose2> to = nearest_free(*goal_);
  if (!to) {
    reason_ = "no free cell near the goal";
    return false;
  }
  try {
    Path path = plan_theta_star(*costmap_, *from, *to, options_.global_planner);
    path.waypoints.back() = *goal_;
    path.waypoints.front() = robot;
    path_ = path.waypoints;
    // The progress made towards the next stuck_progress_m carries over to the new path.
    const double earned = follower_ ? distance_to_goal(robot) - best_distance_m_ : 0.0;
    follower_.emplace(std::move(path.waypoints), options_.follower);
    best_distance_m_ = distance_to_goal(robot) - earned;
    return true;
  } catch (const PlannerError& e) {
    reason_ = e.what();
    return false;
  }
}

void GoalNavigator::refresh_maps(bool force) {
  const std::uint64_t version = robot_.occupancy_version();
  const double now = robot_.now_s();
  if (field_ && version == map_version_) return;
  if (field_ && !force && now - last_refresh_s_ < options_.map_update_period_s) return;
  DistanceFieldOptions field_options;
  field_options.unknown_is_obstacle = true;
  field_.emplace(robot_.occupancy(), field_options);
  CostmapOptions costmap = options_.costmap;
  costmap.robot_radius_m = options_.follower.planner.limits.radius_m + options_.planning_margin_m;
  costmap_.emplace(robot_.occupancy(), *field_, costmap);
  map_version_ = version;
  last_refresh_s_ = now;
}

std::optional<Pose2> GoalNavigator::nearest_free(const Pose2& pose) const {
  const std::optional<CellIndex> cell = costmap_->world_to_cell(pose.translation());
  if (!cell) return std::nullopt;
  const std::optional<CellIndex> free =
      nearest_free_cell(*costmap_, *cell, options_.start_search_radius_m);
  if (!free) return std::nullopt;
  if (*free == *cell) return pose;
  const Eigen::Vector2d p = costmap_->cell_center(*free);
  return Pose2{p.x(), p.y(), pose.theta};
}

}  // namespace vlpg
