#include "core/planning/local/progress_to_goal_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/geometry/angle.h"

namespace vlpg {
namespace {

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("ProgressToGoalOptions.") + field +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

}  // namespace

void ProgressToGoalOptions::validate() const {
  require_positive(heading_weight_m_per_rad, "heading_weight_m_per_rad");
  require_positive(alignment_weight_m_per_rad, "alignment_weight_m_per_rad");
  require_positive(lateral_weight, "lateral_weight");
  require_positive(heading_radius_m, "heading_radius_m");
  require_positive(weight, "weight");
  const double near_goal_weight = kPi * heading_weight_m_per_rad + lateral_weight;
  if (heading_radius_m <= near_goal_weight) {
    throw std::invalid_argument(
        "ProgressToGoalOptions.heading_radius_m must exceed pi * heading_weight_m_per_rad + "
        "lateral_weight = " +
        std::to_string(near_goal_weight) + ", got " + std::to_string(heading_radius_m));
  }
}

}  // namespace vlpg
