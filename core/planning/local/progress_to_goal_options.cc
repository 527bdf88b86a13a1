#include "core/planning/local/progress_to_goal_options.h"

#include <string>

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"

namespace vlpg {

void ProgressToGoalOptions::validate() const {
  const OptionChecks checks("ProgressToGoalOptions");
  checks.positive(heading_weight_m_per_rad, "heading_weight_m_per_rad");
  checks.positive(alignment_weight_m_per_rad, "alignment_weight_m_per_rad");
  checks.positive(lateral_weight, "lateral_weight");
  checks.positive(heading_radius_m, "heading_radius_m");
  checks.positive(weight, "weight");
  const double near_goal_weight = kPi * heading_weight_m_per_rad + lateral_weight;
  checks.require(
      heading_radius_m > near_goal_weight, "heading_radius_m", heading_radius_m,
      "above pi * heading_weight_m_per_rad + lateral_weight = " + std::to_string(near_goal_weight));
}

}  // namespace vlpg
