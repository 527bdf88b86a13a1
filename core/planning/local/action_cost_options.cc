#include "core/planning/local/action_cost_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void ActionCostOptions::validate() const {
  const OptionChecks checks("ActionCostOptions");
  checks.non_negative(v_weight, "v_weight");
  checks.non_negative(w_weight, "w_weight");
}

}  // namespace vlpg
