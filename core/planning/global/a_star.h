#ifndef VLPG_CORE_PLANNING_GLOBAL_A_STAR_H_
#define VLPG_CORE_PLANNING_GLOBAL_A_STAR_H_

#include "core/geometry/pose2.h"
#include "core/planning/costmap.h"
#include "core/planning/global/grid_search_options.h"
#include "core/planning/global/grid_search_scratch.h"
#include "core/planning/path.h"

namespace vlpg {

// 8-connected A* over a Costmap (the baseline Theta* is compared against): moves between cell
// centres, no corner cutting, a move of length L into a cell of cost c costs
// L * (1 + cost_weight * c), octile heuristic. Optimal for that cost. Holds its search scratch,
// so repeated plan() calls allocate only the returned path; not thread-safe.
class AStar {
 public:
  // 'costmap' must outlive the planner. Throws std::invalid_argument for bad 'options'.
  AStar(const Costmap& costmap, const GridSearchOptions& options);

  // Plans from 'start' to 'goal' (map frame). Throws StartOutsideMap, GoalOutsideMap,
  // StartOccupied, GoalOccupied or NoPathFound (all PlannerError).
  Path plan(const Pose2& start, const Pose2& goal);

 private:
  const Costmap& costmap_;
  GridSearchOptions options_;
  GridSearchScratch scratch_;
};

// One-shot A*: builds the scratch for this query only.
Path plan_a_star(const Costmap& costmap, const Pose2& start, const Pose2& goal,
                 const GridSearchOptions& options);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_GLOBAL_A_STAR_H_
