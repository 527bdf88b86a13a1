#include "core/planning/global/grid_search_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>

namespace vlpg {

bool is_move_allowed(const Costmap& costmap, CellIndex from, const GridMove& move) {
  if (costmap.is_lethal(CellIndex{from.x + move.dx, from.y + move.dy})) return false;
  if (move.dx == 0 || move.dy == 0) return true;
  return !costmap.is_lethal(CellIndex{from.x + move.dx, from.y}) &&
         !costmap.is_lethal(CellIndex{from.x, from.y + move.dy});
}

double octile_distance(CellIndex a, CellIndex b) {
  const int dx = std::abs(a.x - b.x);
  const int dy = std::abs(a.y - b.y);
  return static_cast<double>(std::max(dx, dy)) +
         (std::numbers::sqrt2 - 1.0) * static_cast<double>(std::min(dx, dy));
}

std::optional<double> line_traversal_cost(const Costmap& costmap, CellIndex a, CellIndex b,
                                          double cost_weight) {
  const int dx = std::abs(b.x - a.x);
  const int dy = std::abs(b.y - a.y);
  const int sx = b.x > a.x ? 1 : -1;
  const std::int32_t step_x = sx;
  const std::int32_t step_y = b.y > a.y ? costmap.width() : -costmap.width();
  std::int32_t i = costmap.linear_index(a);
  double cost_sum = 0.0;
  int touched = 0;
  // Walks the cells crossed by the centre-to-centre segment, deciding at each step whether it
  // leaves the current cell through a vertical side, a horizontal side or exactly a corner:
  // the vertical side at x-step ix + 1/2 comes before the horizontal one at iy + 1/2 when
  // (2 ix + 1) dy < (2 iy + 1) dx.
  for (int ix = 0, iy = 0; ix < dx || iy < dy;) {
    const std::int64_t decision =
        static_cast<std::int64_t>(2 * ix + 1) * dy - static_cast<std::int64_t>(2 * iy + 1) * dx;
    if (decision == 0) {
      for (const std::int32_t side : {i + step_x, i + step_y}) {
        if (costmap.is_lethal(side)) return std::nullopt;
        cost_sum += costmap.cost(side);
        ++touched;
      }
      i += step_x + step_y;
      ++ix;
      ++iy;
    } else if (decision < 0) {
      i += step_x;
      ++ix;
    } else {
      i += step_y;
      ++iy;
    }
    if (costmap.is_lethal(i)) return std::nullopt;
    cost_sum += costmap.cost(i);
    ++touched;
  }
  if (touched == 0) return 0.0;
  const double length = std::hypot(static_cast<double>(dx), static_cast<double>(dy));
  return length * (1.0 + cost_weight * cost_sum / touched);
}

}  // namespace vlpg
