#include "core/nav/rotation_shim.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"

namespace vlpg {

void RotationShimOptions::validate() const {
  const OptionChecks checks("RotationShimOptions");
  checks.positive(rotate_in_place_rad, "rotate_in_place_rad");
  checks.positive(rotate_gain_per_s, "rotate_gain_per_s");
  checks.positive(max_turn_radps, "max_turn_radps");
  checks.non_negative(min_distance_m, "min_distance_m");
}

UnicycleCommand rotate_towards(const Pose2& robot, const Eigen::Vector2d& target,
                               const UnicycleCommand& planned, const RotationShimOptions& options) {
  const Eigen::Vector2d to_target = target - robot.translation();
  if (to_target.norm() < options.min_distance_m) return planned;
  const double error = angle_difference(robot.theta, std::atan2(to_target.y(), to_target.x()));
  if (std::abs(error) <= options.rotate_in_place_rad) return planned;
  const double w = std::min(options.max_turn_radps, options.rotate_gain_per_s * std::abs(error));
  return {0.0, std::copysign(w, error)};
}

}  // namespace vlpg
