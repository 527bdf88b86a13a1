#include "core/planning/global/grid_search_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void GridSearchOptions::validate() const {
  const OptionChecks checks("GridSearchOptions");
  checks.non_negative(cost_weight, "cost_weight");
  checks.require(max_expansions > 0, "max_expansions", static_cast<double>(max_expansions), "> 0");
}

}  // namespace vlpg
