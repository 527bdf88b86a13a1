#include "core/planning/global/grid_search_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {

void GridSearchOptions::validate() const {
  if (!(std::isfinite(cost_weight) && cost_weight >= 0.0)) {
    throw std::invalid_argument("GridSearchOptions.cost_weight = " + std::to_string(cost_weight) +
                                ": expected a finite value >= 0");
  }
  if (max_expansions <= 0) {
    throw std::invalid_argument("GridSearchOptions.max_expansions = " +
                                std::to_string(max_expansions) + ": expected a value > 0");
  }
}

}  // namespace vlpg
