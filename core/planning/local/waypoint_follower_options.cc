#include "core/planning/local/waypoint_follower_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("WaypointFollowerOptions.") + field +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

}  // namespace

void WaypointFollowerOptions::validate() const {
  require_positive(waypoint_switch_radius_m, "waypoint_switch_radius_m");
  require_positive(goal_tolerance_m, "goal_tolerance_m");
  require_positive(goal_heading_tolerance_rad, "goal_heading_tolerance_rad");
  progress.validate();
  planner.validate();
}

}  // namespace vlpg
