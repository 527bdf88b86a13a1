#ifndef VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_QUERY_H_
#define VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_QUERY_H_

#include <cstdint>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/planning/costmap.h"
#include "core/planning/path.h"

namespace vlpg {

// The start and goal of a grid search, resolved to their (non-lethal) cells.
struct GridQuery {
  CellIndex start_cell;
  CellIndex goal_cell;
  std::int32_t start_index = 0;
  std::int32_t goal_index = 0;
};

// Resolves 'start' and 'goal' to cells of 'costmap'. Throws StartOutsideMap / GoalOutsideMap
// (not finite or off the map) or StartOccupied / GoalOccupied (lethal cell), start first.
GridQuery resolve_grid_query(const Costmap& costmap, const Pose2& start, const Pose2& goal);

// Turns the collision-free chain of cell indices 'cells' (start cell first, goal cell last) into
// a Path from 'start' to 'goal': the exact poses at both ends, joined to their cell centres
// inside their own (convex, free) cells when they are off-centre, intermediate headings along
// the arriving segment. 'search_cost_cells' is the search cost in cells, scaled to metres.
Path make_grid_path(const Costmap& costmap, const Pose2& start, const Pose2& goal,
                    const std::vector<std::int32_t>& cells, std::int64_t expansions,
                    double search_cost_cells);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_QUERY_H_
