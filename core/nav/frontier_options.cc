#include "core/nav/frontier_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void FrontierOptions::validate() const {
  const OptionChecks checks("FrontierOptions");
  checks.require(min_cluster_cells >= 1, "min_cluster_cells", min_cluster_cells, ">= 1");
  checks.positive(goal_search_radius_m, "goal_search_radius_m");
  checks.non_negative(goal_min_clearance_m, "goal_min_clearance_m");
}

}  // namespace vlpg
