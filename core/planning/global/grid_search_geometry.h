#ifndef VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_GEOMETRY_H_
#define VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_GEOMETRY_H_

#include <array>
#include <numbers>
#include <optional>

#include "core/map/occupancy_grid.h"
#include "core/planning/costmap.h"

namespace vlpg {

// One of the eight moves to a neighbouring cell; 'length' in cells.
struct GridMove {
  int dx;
  int dy;
  double length;
};

inline constexpr std::array<GridMove, 8> kGridMoves{{{1, 0, 1.0},
                                                     {-1, 0, 1.0},
                                                     {0, 1, 1.0},
                                                     {0, -1, 1.0},
                                                     {1, 1, std::numbers::sqrt2},
                                                     {1, -1, std::numbers::sqrt2},
                                                     {-1, 1, std::numbers::sqrt2},
                                                     {-1, -1, std::numbers::sqrt2}}};

// Whether 'move' from the in-bounds cell 'from' lands on an in-bounds, non-lethal cell without
// cutting a corner: a diagonal move needs both cells it squeezes between to be non-lethal, so
// the centre-to-centre segment only touches non-lethal cells.
bool is_move_allowed(const Costmap& costmap, CellIndex from, const GridMove& move);

// Octile distance between the centres of 'a' and 'b', in cells: the 8-connected shortest length,
// an admissible and consistent heuristic for every move cost >= its length.
double octile_distance(CellIndex a, CellIndex b);

// Cost, in cells, of the straight segment from the centre of 'a' to the centre of 'b' (both in
// bounds): its length * (1 + 'cost_weight' * mean cost of the supercover cells after 'a'), or
// nullopt if any cell the segment touches is lethal. Where it passes exactly through a cell
// corner both side cells count as touched, so a segment that passes is collision-free.
std::optional<double> line_traversal_cost(const Costmap& costmap, CellIndex a, CellIndex b,
                                          double cost_weight);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_GLOBAL_GRID_SEARCH_GEOMETRY_H_
