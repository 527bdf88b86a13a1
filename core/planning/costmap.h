#ifndef VLPG_CORE_PLANNING_COSTMAP_H_
#define VLPG_CORE_PLANNING_COSTMAP_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/map/distance_field.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

struct CostmapOptions {
  double robot_radius_m = 0.2;      // m; cells nearer than this to an obstacle are lethal.
  double clearance_radius_m = 0.6;  // m; cells at least this far from obstacles cost 0.
  double inscribed_cost = 0.9;      // Cost of a cell exactly at robot_radius_m, in (0, 1).
  double cost_decay_per_m = 5.0;    // 1/m; exponential decay rate of the cost beyond the radius.
  bool unknown_is_obstacle = true;  // Unknown cells are lethal (and inflated) when true.

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// A planning costmap built once from an occupancy grid: lethal cells (occupied, unknown when
// 'unknown_is_obstacle', or nearer than the robot radius to an obstacle) and, elsewhere, a
// traversal cost in [0, 1) that decays exponentially from 'inscribed_cost' at the robot radius
// to 0 at the clearance radius. Distances are between cell centres (exact EDT).
class Costmap {
 public:
  static constexpr float kLethalCost = 1.0f;  // Stored for lethal cells; all others are below.

  // Builds the distance field itself, with 'options.unknown_is_obstacle'.
  Costmap(const OccupancyGrid& grid, const CostmapOptions& options);
  // Uses 'field', which must have been built from 'grid' (same size, else
  // std::invalid_argument); unknown cells are lethal per 'options' whatever the field assumed.
  Costmap(const OccupancyGrid& grid, const DistanceField& field, const CostmapOptions& options);

  int width() const { return grid_.width(); }
  int height() const { return grid_.height(); }
  double resolution() const { return grid_.resolution(); }  // Metres per cell.
  const CostmapOptions& options() const { return options_; }
  std::int32_t cell_count() const { return static_cast<std::int32_t>(cost_.size()); }

  bool in_bounds(CellIndex c) const { return grid_.in_bounds(c); }
  std::int32_t linear_index(CellIndex c) const { return grid_.linear_index(c); }
  CellIndex cell_of_index(std::int32_t i) const { return grid_.cell_of_index(i); }
  std::optional<CellIndex> world_to_cell(const Eigen::Vector2d& p) const {
    return grid_.world_to_cell(p);
  }
  Eigen::Vector2d cell_center(CellIndex c) const { return grid_.cell_center(c); }

  // Cost of the cell of linear index 'i' (in range): kLethalCost or a value in [0, 1).
  float cost(std::int32_t i) const { return cost_[static_cast<std::size_t>(i)]; }
  bool is_lethal(std::int32_t i) const { return cost(i) >= kLethalCost; }
  // Out-of-bounds cells are lethal.
  bool is_lethal(CellIndex c) const { return !in_bounds(c) || is_lethal(linear_index(c)); }
  // Distance from the centre of in-bounds cell 'c' to the nearest obstacle centre, metres.
  double clearance_m(CellIndex c) const;

 private:
  OccupancyGrid grid_;
  CostmapOptions options_;
  std::vector<float> cost_;         // Row-major like the grid.
  std::vector<float> clearance_m_;  // Row-major like the grid.
};

// 'cell' when it is not lethal, else the nearest non-lethal cell within 'radius_m' of it (cell
// centre distance); nullopt when there is none.
std::optional<CellIndex> nearest_free_cell(const Costmap& costmap, CellIndex cell, double radius_m);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_COSTMAP_H_
