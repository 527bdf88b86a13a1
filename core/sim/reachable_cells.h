#ifndef VLPG_CORE_SIM_REACHABLE_CELLS_H_
#define VLPG_CORE_SIM_REACHABLE_CELLS_H_

#include <cstdint>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

// The cells of 'map' a disc robot of 'radius_m' can drive its centre to from 'start': free
// cells farther than 'radius_m' from every occupied or unknown cell (centre to centre),
// 4-connected to the start's cell. 1 where reachable, by linear index; all 0 when the start
// itself has no such clearance or lies outside the map.
std::vector<std::uint8_t> reachable_cells(const OccupancyGrid& map, const Pose2& start,
                                          double radius_m);

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_REACHABLE_CELLS_H_
