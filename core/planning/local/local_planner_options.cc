#include "core/planning/local/local_planner_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {

void LocalPlannerOptions::validate() const {
  limits.validate();
  control.validate();
  rollout.validate();
  collision.validate();
  action.validate();
  optimizer.validate();
  if (!std::isfinite(collision_cost) || collision_cost < 0.0) {
    throw std::invalid_argument(
        "LocalPlannerOptions.collision_cost must be non-negative and finite, got " +
        std::to_string(collision_cost));
  }
}

}  // namespace vlpg
