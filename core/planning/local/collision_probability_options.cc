#include "core/planning/local/collision_probability_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {

void CollisionProbabilityOptions::validate() const {
  if (!std::isfinite(pose_sigma_m) || pose_sigma_m <= 0.0) {
    throw std::invalid_argument(
        "CollisionProbabilityOptions.pose_sigma_m must be positive and finite, got " +
        std::to_string(pose_sigma_m));
  }
}

}  // namespace vlpg
