#ifndef VLPG_SERVER_SERVICE_EXPLORATION_BOUNDS_H_
#define VLPG_SERVER_SERVICE_EXPLORATION_BOUNDS_H_

#include <optional>

namespace vlpg::server {

// What an exploration was asked to stop at, besides running out of frontiers and unseen places.
struct ExplorationBounds {
  std::optional<double> max_robot_time_s;  // Robot time, s, > 0; unset: the service's cap.
  std::optional<double> max_area_m2;       // Known free area of the robot's map, m^2, > 0.
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_EXPLORATION_BOUNDS_H_
