#ifndef VLPG_CORE_SEARCH_PROBABILITY_MAP_SNAPSHOT_H_
#define VLPG_CORE_SEARCH_PROBABILITY_MAP_SNAPSHOT_H_

#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/search/probability_map.h"

namespace vlpg {

// A copy of an object localization probability map (paper Sec. IV-B) for events and figures:
// p_l per cell of its local window, row-major from the lower-left cell like OccupancyGrid.
struct ProbabilityMapSnapshot {
  int width = 0;
  int height = 0;
  double resolution_m = 0.0;  // Metres per cell.
  Pose2 origin;               // World pose of the lower-left corner of the window.
  std::vector<float> p_l;     // Size width * height, in [0, 1].
};

// Copies p_l of 'map' over its 'window' (the grid the map was built on).
ProbabilityMapSnapshot snapshot_of(const ProbabilityMap& map, const OccupancyGrid& window);

}  // namespace vlpg

#endif  // VLPG_CORE_SEARCH_PROBABILITY_MAP_SNAPSHOT_H_
