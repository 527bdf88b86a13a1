#ifndef VLPG_CORE_PLANNING_LOCAL_GRACEFUL_CONTROL_H_
#define VLPG_CORE_PLANNING_LOCAL_GRACEFUL_CONTROL_H_

#include "core/geometry/pose2.h"
#include "core/planning/local/graceful_control_options.h"
#include "core/planning/local/graceful_control_target.h"
#include "core/planning/unicycle_command.h"

namespace vlpg {

// Returns 'target' (map frame) in the egocentric polar coordinates of a robot at 'robot'.
EgocentricTarget to_egocentric(const Pose2& robot, const Pose2& target);

// Returns the map-frame pose of 'target', given in the egocentric coordinates of 'robot'.
Pose2 from_egocentric(const Pose2& robot, const EgocentricTarget& target);

// Curvature, 1/m, that steers towards 'target' (Park & Kuipers 2011):
// kappa = -1/r [k2 (delta - atan(-k1 theta)) + (1 + k1 / (1 + (k1 theta)^2)) sin delta].
// 'target.r_m' must be positive.
double graceful_curvature(const EgocentricTarget& target, const GracefulControlOptions& options);

// The command of the law towards 'target' from 'robot' with speed bound 'v_max_mps':
// v = min(v_max / (1 + beta |kappa|^lambda), approach_gain * r) and w = kappa v; zero within
// the arrival radius. Velocity and acceleration limits are applied by the caller.
UnicycleCommand graceful_command(const Pose2& robot, const Pose2& target, double v_max_mps,
                                 const GracefulControlOptions& options);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_GRACEFUL_CONTROL_H_
