#include "core/planning/local/collision_probability_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void CollisionProbabilityOptions::validate() const {
  const OptionChecks checks("CollisionProbabilityOptions");
  checks.positive(pose_sigma_m, "pose_sigma_m");
}

}  // namespace vlpg
