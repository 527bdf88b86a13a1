#ifndef VLPG_CORE_SIM_EXPLORATION_MAP_H_
#define VLPG_CORE_SIM_EXPLORATION_MAP_H_

#include <cstdint>
#include <vector>

#include "core/geometry/fov_rasterizer.h"
#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

// The simulated robot's SLAM: the true map's geometry with every cell unknown until a 360-degree
// range sensor sees it (a real robot maps with its lidar; the camera only feeds the VLPG), so it
// has frontiers as a real robot's map does. Seen cells take their true value; the sensor sees
// what FovRasterizer lights on the true map, as four 90-degree sectors.
class ExplorationMap {
 public:
  // Keeps a reference to 'truth', which must outlive this. Throws std::invalid_argument unless
  // 'range_m' is positive and finite.
  ExplorationMap(const OccupancyGrid& truth, double range_m);
  ExplorationMap(OccupancyGrid&& truth, double range_m) = delete;

  // Marks the cells seen from 'pose' as known; returns how many were unknown before.
  std::int64_t observe(const Pose2& pose);

  const OccupancyGrid& known() const { return known_; }
  std::int64_t free_cells() const { return free_cells_; }  // Known free cells.
  double free_area_m2() const { return static_cast<double>(free_cells_) * known_.cell_area(); }

 private:
  const OccupancyGrid& truth_;
  OccupancyGrid known_;
  FovRasterizer rasterizer_;
  std::vector<std::int32_t> seen_;
  std::int64_t free_cells_ = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_EXPLORATION_MAP_H_
