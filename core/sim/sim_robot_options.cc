#include "core/sim/sim_robot_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void SimRobotOptions::validate() const {
  const OptionChecks checks("SimRobotOptions");
  checks.positive(control_period_s, "control_period_s");
  checks.non_negative(contact_tolerance_m, "contact_tolerance_m");
  checks.non_negative(odometry_v_sigma, "odometry_v_sigma");
  checks.non_negative(odometry_w_sigma, "odometry_w_sigma");
  checks.non_negative(odometry_xy_sigma_m, "odometry_xy_sigma_m");
  checks.non_negative(odometry_theta_sigma_rad, "odometry_theta_sigma_rad");
}

}  // namespace vlpg
