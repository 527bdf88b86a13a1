#include "core/planning/costmap.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/options/option_checks.h"

namespace vlpg {

void CostmapOptions::validate() const {
  const OptionChecks checks("CostmapOptions");
  checks.non_negative(robot_radius_m, "robot_radius_m");
  checks.require(std::isfinite(clearance_radius_m) && clearance_radius_m >= robot_radius_m,
                 "clearance_radius_m", clearance_radius_m, "a finite value >= robot_radius_m");
  checks.require(inscribed_cost >= 0.0 && inscribed_cost < 1.0, "inscribed_cost", inscribed_cost,
                 "a value in [0, 1)");
  checks.non_negative(cost_decay_per_m, "cost_decay_per_m");
}

Costmap::Costmap(const OccupancyGrid& grid, const CostmapOptions& options)
    : Costmap(grid, DistanceField(grid, {options.unknown_is_obstacle}), options) {}

Costmap::Costmap(const OccupancyGrid& grid, const DistanceField& field,
                 const CostmapOptions& options)
    : grid_(grid), options_(options) {
  options_.validate();
  if (field.width() != grid.width() || field.height() != grid.height()) {
    throw std::invalid_argument("Costmap: distance field is " + std::to_string(field.width()) +
                                "x" + std::to_string(field.height()) + " cells but the grid is " +
                                std::to_string(grid.width()) + "x" + std::to_string(grid.height()));
  }
  const auto count = static_cast<std::size_t>(grid.width()) * grid.height();
  cost_.resize(count);
  clearance_m_.resize(count);
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(count); ++i) {
    const CellIndex c = grid.cell_of_index(i);
    const double d = field.at(c);
    const auto k = static_cast<std::size_t>(i);
    clearance_m_[k] = static_cast<float>(d);
    const bool obstacle =
        grid.is_occupied(c) || (options_.unknown_is_obstacle && grid.is_unknown(c));
    if (obstacle || d < options_.robot_radius_m) {
      cost_[k] = kLethalCost;
    } else if (d >= options_.clearance_radius_m) {
      cost_[k] = 0.0f;
    } else {
      const double decay = std::exp(-options_.cost_decay_per_m * (d - options_.robot_radius_m));
      cost_[k] = static_cast<float>(options_.inscribed_cost * decay);
    }
  }
}

double Costmap::clearance_m(CellIndex c) const {
  return clearance_m_[static_cast<std::size_t>(linear_index(c))];
}

std::optional<CellIndex> nearest_free_cell(const Costmap& costmap, CellIndex cell,
                                           double radius_m) {
  if (!costmap.is_lethal(cell)) return cell;
  const int radius = static_cast<int>(std::ceil(radius_m / costmap.resolution()));
  std::optional<CellIndex> best;
  int best_d2 = std::numeric_limits<int>::max();
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const CellIndex c{cell.x + dx, cell.y + dy};
      const int d2 = dx * dx + dy * dy;
      if (d2 <= radius * radius && d2 < best_d2 && !costmap.is_lethal(c)) {
        best = c;
        best_d2 = d2;
      }
    }
  }
  return best;
}

}  // namespace vlpg
