#ifndef VLPG_CORE_NAV_EXPLORATION_RESULT_H_
#define VLPG_CORE_NAV_EXPLORATION_RESULT_H_

#include <cstdint>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

enum class ExplorationStop {
  kNoReachableFrontier,  // Done: every frontier was explored or given up.
  kMaxSimTime,           // ExplorationOptions.max_sim_time_s ran out.
  kStoppedByView,        // ExplorationCallbacks.stop_on_view asked to stop.
};

// What an exploration did and built.
struct ExplorationResult {
  ExplorationStop stop = ExplorationStop::kNoReachableFrontier;
  // The map the sensor built (unknown = -1); a 1-cell placeholder until explore() returns.
  OccupancyGrid known_map = OccupancyGrid::filled(1, 1, 1.0, Pose2{}, OccupancyGrid::kUnknown);
  std::vector<Pose2> trajectory;            // True pose after every control period, from the start.
  std::vector<Pose2> estimated_trajectory;  // Odometry pose at the same instants.
  std::int64_t nodes_offered = 0;           // Views handed to on_node.
  std::int64_t nodes_inserted = 0;          // Of them, inserted.
  double explored_m2 = 0.0;                 // Known free area, m^2.
  double sim_time_s = 0.0;                  // Robot time, s.
  double wall_s = 0.0;                      // Wall time, s.
  double driven_m = 0.0;                    // Path length of the true trajectory, m.
  std::int64_t collisions = 0;              // Steps that ended at a contact with the true map.
  std::int64_t goals_reached = 0;           // Frontier goals reached, or seen on the way.
  std::int64_t goals_abandoned = 0;         // Frontier goals given up (no path, stuck).
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_EXPLORATION_RESULT_H_
