#ifndef VLPG_CORE_NAV_EXPLORATION_RESULT_H_
#define VLPG_CORE_NAV_EXPLORATION_RESULT_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

enum class ExplorationStop {
  kNoReachableFrontier,  // Done: every frontier was explored or given up.
  kMaxRobotTime,         // ExplorationOptions.max_robot_time_s ran out.
  kStoppedByView,        // ExplorationCallbacks.stop_on_frame asked to stop.
  kCanceled,             // ExplorationController::cancel().
};

// Unseen free cells exploration gave up on, and why.
struct CoverageGap {
  Eigen::Vector2d aim = Eigen::Vector2d::Zero();  // Where the patch is, map frame, m.
  double area_m2 = 0.0;                           // How much stayed unseen, m^2.
  std::string reason;
};

// What an exploration did and built.
struct ExplorationResult {
  ExplorationStop stop = ExplorationStop::kNoReachableFrontier;
  std::string reason;  // Why it ended, in words.
  // The robot's map at the end (unknown = -1); a 1-cell placeholder until it ends.
  OccupancyGrid known_map = OccupancyGrid::filled(1, 1, 1.0, Pose2{}, OccupancyGrid::kUnknown);
  std::vector<Pose2> trajectory;     // The robot's pose estimate at every control period.
  std::int64_t nodes_offered = 0;    // Views handed to on_node.
  std::int64_t nodes_inserted = 0;   // Of them, inserted.
  double explored_m2 = 0.0;          // Known free area, m^2.
  double robot_time_s = 0.0;         // Robot time, s.
  double wall_s = 0.0;               // Wall time, s.
  std::int64_t goals_reached = 0;    // Frontier goals reached, or seen on the way.
  std::int64_t goals_abandoned = 0;  // Frontier goals given up (no path, stuck).
  std::int64_t frontiers_left = 0;   // Frontiers at the end (unreachable or given up).
  std::int64_t coverage_goals = 0;   // Viewpoints driven to for camera coverage.
  // Of the free cells connected to the robot, the fraction the camera saw within its coverage
  // range, in [0, 1]; 0 with coverage off.
  double seen_fraction = 0.0;
  std::int64_t reachable_free_cells = 0;  // The denominator of seen_fraction.
  std::vector<CoverageGap> given_up;      // What stayed unseen, and why.
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_EXPLORATION_RESULT_H_
