#ifndef VLPG_CORE_PLANNING_GLOBAL_THETA_STAR_H_
#define VLPG_CORE_PLANNING_GLOBAL_THETA_STAR_H_

#include "core/geometry/pose2.h"
#include "core/planning/costmap.h"
#include "core/planning/global/grid_search_options.h"
#include "core/planning/global/grid_search_scratch.h"
#include "core/planning/path.h"

namespace vlpg {

// Theta* (Nash, Daniel, Koenig & Felner, AAAI 2007), the paper's global planner: A* over the same
// 8-connected moves and costs as AStar, where a node may instead take its parent's parent as
// parent when the straight segment between them touches no lethal cell (path 2). Path 2 is kept
// only when its line cost (line_traversal_cost) is no higher than the 8-connected move (path 1),
// so every node's cost is at most what A* would give it and, with cost_weight 0, the path is
// never longer than A*'s. Same octile heuristic, scratch reuse and failures as AStar.
class ThetaStar {
 public:
  // 'costmap' must outlive the planner. Throws std::invalid_argument for bad 'options'.
  ThetaStar(const Costmap& costmap, const GridSearchOptions& options);

  // Plans from 'start' to 'goal' (map frame). Throws StartOutsideMap, GoalOutsideMap,
  // StartOccupied, GoalOccupied or NoPathFound (all PlannerError).
  Path plan(const Pose2& start, const Pose2& goal);

 private:
  // Relaxes the allowed neighbour 'next' (index 'n') of the expanded cell 'i'.
  void relax(std::int32_t i, CellIndex next, std::int32_t n, double move_cost, CellIndex goal);

  const Costmap& costmap_;
  GridSearchOptions options_;
  GridSearchScratch scratch_;
};

// One-shot Theta*: builds the scratch for this query only.
Path plan_theta_star(const Costmap& costmap, const Pose2& start, const Pose2& goal,
                     const GridSearchOptions& options);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_GLOBAL_THETA_STAR_H_
