#include "core/planning/local/progress_to_goal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/geometry/angle.h"

namespace vlpg {

ProgressToGoal::ProgressToGoal(std::vector<Pose2> waypoints, const ProgressToGoalOptions& options)
    : waypoints_(std::move(waypoints)), options_(options) {
  options_.validate();
  if (waypoints_.empty()) throw std::invalid_argument("ProgressToGoal: no waypoints");
  for (std::size_t j = 0; j < waypoints_.size(); ++j) {
    if (!waypoints_[j].is_finite()) {
      throw std::invalid_argument("ProgressToGoal: waypoint " + std::to_string(j) +
                                  " is not finite");
    }
  }
  remaining_m_.assign(waypoints_.size(), 0.0);
  for (std::size_t j = waypoints_.size() - 1; j-- > 0;) {
    remaining_m_[j] = remaining_m_[j + 1] + distance(waypoints_[j], waypoints_[j + 1]);
  }
}

void ProgressToGoal::set_active(std::size_t index) {
  active_ = std::min(index, waypoints_.size() - 1);
}

double ProgressToGoal::navigation_distance(const Pose2& pose) const {
  const Eigen::Vector2d p = pose.translation();
  const Pose2& goal = waypoints_.back();
  const double to_goal = (p - goal.translation()).norm();
  const double fade = std::max(0.0, 1.0 - to_goal / options_.heading_radius_m);
  const double path = path_distance(p);
  // Far from the goal, facing away from the waypoint costs, so that turning around pays off
  // within a horizon; near it, the goal heading takes over.
  const Eigen::Vector2d to_lookahead = waypoints_[active_].translation() - p;
  const double misalignment =
      to_lookahead.squaredNorm() > 0.0
          ? std::abs(angle_difference(pose.theta, std::atan2(to_lookahead.y(), to_lookahead.x())))
          : 0.0;
  if (!at_last_waypoint()) {
    return path + options_.alignment_weight_m_per_rad * misalignment * (1.0 - fade);
  }
  const double heading_error = std::abs(angle_difference(pose.theta, goal.theta));
  const Eigen::Vector2d offset = p - goal.translation();
  const double lateral =
      std::abs(std::cos(goal.theta) * offset.y() - std::sin(goal.theta) * offset.x());
  return path + options_.alignment_weight_m_per_rad * misalignment * (1.0 - fade) +
         (options_.heading_weight_m_per_rad * heading_error + options_.lateral_weight * lateral) *
             fade;
}

double ProgressToGoal::path_distance(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d w = waypoints_[active_].translation();
  if (at_last_waypoint()) return (p - w).norm();
  const Eigen::Vector2d leg = waypoints_[active_ + 1].translation() - w;
  const double leg_length = leg.norm();
  const double along = leg_length > 0.0 ? (p - w).dot(leg) / leg_length : 0.0;
  if (along <= 0.0) return (p - w).norm() + remaining_m_[active_];
  const double t = std::min(along, leg_length);
  const Eigen::Vector2d projection = w + leg * (t / leg_length);
  return (p - projection).norm() + remaining_m_[active_] - t;
}

double ProgressToGoal::segment_cost(const Trajectory& trajectory, std::size_t begin,
                                    std::size_t end) const {
  return options_.weight *
         (navigation_distance(trajectory[end].pose) - navigation_distance(trajectory[begin].pose));
}

}  // namespace vlpg
