#ifndef VLPG_CORE_NAV_ROTATION_SHIM_H_
#define VLPG_CORE_NAV_ROTATION_SHIM_H_

#include <Eigen/Core>

#include "core/geometry/pose2.h"
#include "core/planning/unicycle_command.h"

namespace vlpg {

// Nav2's RotationShimController idea: facing far away from the path, turn in place first (the
// local planner's short search turns slowly from there).
struct RotationShimOptions {
  double rotate_in_place_rad = 0.9;  // Turn in place beyond this heading error, rad, > 0.
  double rotate_gain_per_s = 2.0;    // Turn rate per radian of heading error, 1/s, > 0.
  double max_turn_radps = 1.0;       // Turn rate cap (the robot's w_max), rad/s, > 0.
  double min_distance_m = 0.1;       // Targets nearer than this never trigger a turn, m, >= 0.

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// Returns 'planned' unless 'robot' faces more than rotate_in_place_rad away from 'target' (a
// world point at least min_distance_m away); then a pure turn towards it.
UnicycleCommand rotate_towards(const Pose2& robot, const Eigen::Vector2d& target,
                               const UnicycleCommand& planned, const RotationShimOptions& options);

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_ROTATION_SHIM_H_
