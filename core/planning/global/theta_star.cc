#include "core/planning/global/theta_star.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/planning/global/grid_search_geometry.h"
#include "core/planning/global/grid_search_query.h"
#include "core/planning/global/planner_error.h"

namespace vlpg {

ThetaStar::ThetaStar(const Costmap& costmap, const GridSearchOptions& options)
    : costmap_(costmap), options_(options), scratch_(costmap.cell_count()) {
  options_.validate();
}

Path ThetaStar::plan(const Pose2& start, const Pose2& goal) {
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
      const double move_cost = move.length * (1.0 + options_.cost_weight * costmap_.cost(n));
      relax(i, next, n, move_cost, query.goal_cell);
    }
  }
  throw NoPathFound(start, goal, expansions, "the goal is unreachable");
}

void ThetaStar::relax(std::int32_t i, CellIndex next, std::int32_t n, double move_cost,
                      CellIndex goal) {
  double best_g = scratch_.g(i) + move_cost;  // Path 1: through 'i'.
  std::int32_t best_parent = i;
  const std::int32_t p = scratch_.parent(i);
  if (p != i) {
    // Path 2: straight from the grandparent. A line costs at least its length, so skip the
    // line-of-sight walk when even that cannot beat path 1 or the node's current g.
    const CellIndex from = costmap_.cell_of_index(p);
    const double bound = scratch_.is_seen(n) ? std::min(best_g, scratch_.g(n)) : best_g;
    const double length =
        std::hypot(static_cast<double>(next.x - from.x), static_cast<double>(next.y - from.y));
    if (scratch_.g(p) + length <= bound) {
      const std::optional<double> line =
          line_traversal_cost(costmap_, from, next, options_.cost_weight);
      if (line && scratch_.g(p) + *line <= best_g) {
        best_g = scratch_.g(p) + *line;
        best_parent = p;
      }
    }
  }
  if (scratch_.is_seen(n) && best_g >= scratch_.g(n)) return;
  scratch_.open(n, best_g, best_parent, best_g + octile_distance(next, goal));
}

Path plan_theta_star(const Costmap& costmap, const Pose2& start, const Pose2& goal,
                     const GridSearchOptions& options) {
  return ThetaStar(costmap, options).plan(start, goal);
}

}  // namespace vlpg
