#include "core/planning/global/a_star.h"

#include "core/planning/global/grid_search_geometry.h"
#include "core/planning/global/grid_search_query.h"
#include "core/planning/global/planner_error.h"

namespace vlpg {

AStar::AStar(const Costmap& costmap, const GridSearchOptions& options)
    : costmap_(costmap), options_(options), scratch_(costmap.cell_count()) {
  options_.validate();
}

Path AStar::plan(const Pose2& start, const Pose2& goal) {
  const GridQuery query = resolve_grid_query(costmap_, start, goal);
  scratch_.begin_query();
  scratch_.open(query.start_index, 0.0, query.start_index,
                octile_distance(query.start_cell, query.goal_cell));
  std::int64_t expansions = 0;
  for (std::int32_t i = scratch_.pop_best(); i >= 0; i = scratch_.pop_best()) {
    if (i == query.goal_index) {
      return make_grid_path(costmap_, start, goal, scratch_.chain_to(i), expansions, scratch_.g(i));
    }
    if (++expansions > options_.max_expansions) {
      throw NoPathFound(start, goal, expansions - 1, "expansion limit reached");
    }
    const CellIndex cell = costmap_.cell_of_index(i);
    for (const GridMove& move : kGridMoves) {
      if (!is_move_allowed(costmap_, cell, move)) continue;
      const CellIndex next{cell.x + move.dx, cell.y + move.dy};
      const std::int32_t n = costmap_.linear_index(next);
      if (scratch_.is_closed(n)) continue;
      const double g =
          scratch_.g(i) + move.length * (1.0 + options_.cost_weight * costmap_.cost(n));
      if (scratch_.is_seen(n) && g >= scratch_.g(n)) continue;
      scratch_.open(n, g, i, g + octile_distance(next, query.goal_cell));
    }
  }
  throw NoPathFound(start, goal, expansions, "the goal is unreachable");
}

Path plan_a_star(const Costmap& costmap, const Pose2& start, const Pose2& goal,
                 const GridSearchOptions& options) {
  return AStar(costmap, options).plan(start, goal);
}

}  // namespace vlpg
