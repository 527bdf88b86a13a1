#include "core/planning/local/local_planner_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void LocalPlannerOptions::validate() const {
  const OptionChecks checks("LocalPlannerOptions");
  limits.validate();
  control.validate();
  rollout.validate();
  collision.validate();
  action.validate();
  optimizer.validate();
  checks.non_negative(collision_cost, "collision_cost");
}

}  // namespace vlpg
