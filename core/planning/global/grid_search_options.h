#ifndef VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_OPTIONS_H_
#define VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_OPTIONS_H_

#include <cstdint>

namespace vlpg {

// Options shared by the grid searches (A*, Theta*). A move of length L across cells of
// traversal cost c costs L * (1 + cost_weight * c).
struct GridSearchOptions {
  // 3 keeps Theta* paths >= ~0.55 m off walls, which the local planner's collision risk needs
  // to round corners (tests/core/planning/navigation_integration_test.cc).
  double cost_weight = 3.0;               // w_cost, unitless, >= 0; 0 gives shortest paths.
  std::int64_t max_expansions = 1000000;  // Nodes, > 0; the search fails with NoPathFound beyond.

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_OPTIONS_H_
