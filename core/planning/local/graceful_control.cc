#include "core/planning/local/graceful_control.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"

namespace vlpg {

EgocentricTarget to_egocentric(const Pose2& robot, const Pose2& target) {
  const double dx = target.x - robot.x;
  const double dy = target.y - robot.y;
  const double line_of_sight = std::atan2(dy, dx);
  return {std::hypot(dx, dy), wrap_angle(target.theta - line_of_sight),
          wrap_angle(robot.theta - line_of_sight)};
}

Pose2 from_egocentric(const Pose2& robot, const EgocentricTarget& target) {
  const double line_of_sight = robot.theta - target.delta_rad;
  return {robot.x + target.r_m * std::cos(line_of_sight),
          robot.y + target.r_m * std::sin(line_of_sight),
          wrap_angle(line_of_sight + target.theta_rad)};
}

double graceful_curvature(const EgocentricTarget& target, const GracefulControlOptions& options) {
  const double k1_theta = options.k1 * target.theta_rad;
  const double reference_heading = std::atan(-k1_theta);
  const double bracket =
      options.k2 * (target.delta_rad - reference_heading) +
      (1.0 + options.k1 / (1.0 + k1_theta * k1_theta)) * std::sin(target.delta_rad);
  return -bracket / target.r_m;
}

UnicycleCommand graceful_command(const Pose2& robot, const Pose2& target, double v_max_mps,
                                 const GracefulControlOptions& options) {
  const EgocentricTarget egocentric = to_egocentric(robot, target);
  if (egocentric.r_m < options.arrival_radius_m) return {};
  const double kappa = graceful_curvature(egocentric, options);
  // lambda is 2 by default; kappa^2 is the same number as pow()'s, at a fraction of its cost.
  const double bend =
      options.lambda == 2.0 ? kappa * kappa : std::pow(std::abs(kappa), options.lambda);
  const double v_curvature = v_max_mps / (1.0 + options.beta * bend);
  const double v = std::min(v_curvature, options.approach_gain_per_s * egocentric.r_m);
  return {v, kappa * v};
}

}  // namespace vlpg
