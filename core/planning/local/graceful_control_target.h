#ifndef VLPG_CORE_PLANNING_LOCAL_GRACEFUL_CONTROL_TARGET_H_
#define VLPG_CORE_PLANNING_LOCAL_GRACEFUL_CONTROL_TARGET_H_

namespace vlpg {

// A target pose in the egocentric polar coordinates of Park & Kuipers (ICRA 2011): seen from the
// robot, the target lies at range 'r_m' along the line of sight; 'theta_rad' is the target's
// orientation and 'delta_rad' the robot's heading, both measured from that line of sight.
struct EgocentricTarget {
  double r_m = 0.0;        // Distance from the robot to the target position, m.
  double theta_rad = 0.0;  // Target orientation relative to the line of sight, rad.
  double delta_rad = 0.0;  // Robot heading relative to the line of sight, rad.
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_GRACEFUL_CONTROL_TARGET_H_
