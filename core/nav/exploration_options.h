#ifndef VLPG_CORE_NAV_EXPLORATION_OPTIONS_H_
#define VLPG_CORE_NAV_EXPLORATION_OPTIONS_H_

#include <cstdint>

#include "core/geometry/camera_model.h"
#include "core/nav/frontier_options.h"
#include "core/planning/costmap.h"
#include "core/planning/global/grid_search_options.h"
#include "core/planning/local/waypoint_follower_options.h"
#include "core/planning/unicycle_limits.h"
#include "core/sim/sim_robot_options.h"

namespace vlpg {

// Frontier exploration that builds the VLPG (paper Sec. III-A) with the simulated robot.
struct ExplorationOptions {
  double node_period_s = 0.1;        // A VLPG node is offered this often, robot time, s, > 0.
  double max_sim_time_s = 1800.0;    // Exploration stops after this much robot time, s, > 0.
  double sensor_range_m = 4.0;       // Range of the 360-degree mapping sensor (a lidar), m, > 0.
  double map_update_period_s = 1.0;  // Costmap and distance field rebuilt at most this often, s.
  double replan_period_s = 2.0;      // Theta* re-run to the current goal this often, s, > 0.
  double stuck_timeout_s = 10.0;     // A goal not 0.25 m closer after this long is given up, s.
  double blacklist_radius_m = 0.5;  // Frontiers whose goal is this near a given-up one are skipped.
  // Facing farther than this from the next waypoint, the robot turns in place first, rad, > 0.
  double rotate_in_place_rad = 0.9;
  double rotate_gain_per_s = 2.0;  // Turn rate per radian of heading error when it does, 1/s, > 0.
  double progress_period_s = 5.0;  // on_progress is called this often, robot time, s, > 0.
  std::uint64_t encoder_seed = 7;  // Seeds the encoder noise of node k as encoder_seed + k.
  UnicycleLimits limits;           // Robot kinematics and footprint.
  SimRobotOptions robot;           // Control period and odometry noise.
  CameraOptions camera;            // The camera whose views become VLPG nodes.
  FrontierOptions frontier;        // Frontier clusters and their goals.
  CostmapOptions costmap;          // Planning costmap of the known map (unknown is lethal).
  GridSearchOptions search;        // Theta*.
  WaypointFollowerOptions follower = default_follower();  // Local planner, cheaper than default.

  // The follower for exploration: any final heading, 0.25 m goal tolerance and a local planner
  // search of 60 + 30 rollouts, so that a house is explored in seconds of wall time.
  static WaypointFollowerOptions default_follower();
  // Throws std::invalid_argument naming the first field out of range (parts included).
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_EXPLORATION_OPTIONS_H_
