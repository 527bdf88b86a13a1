#ifndef VLPG_CORE_NAV_OBJECT_SEARCH_OPTIONS_H_
#define VLPG_CORE_NAV_OBJECT_SEARCH_OPTIONS_H_

#include "core/nav/exploration_options.h"

namespace vlpg {

// A mission's search for an object its VLPG does not know (ObjectSearch).
struct ObjectSearchOptions {
  // Frontiers of the robot's map, then camera coverage of the free cells the graph's views and
  // the search have not seen. Its max_robot_time_s is replaced by what is left of the mission's
  // max_duration_s; node_period_s is how often the camera's view is marked seen.
  ExplorationOptions exploration;
  // A detection is approached to this distance from the object point it boxes, facing it, as
  // the frontier baseline does (then the mission's navigation and centering), m, > 0.
  double approach_distance_m = 1.5;

  // Throws std::invalid_argument naming the first field out of range (parts included).
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_OBJECT_SEARCH_OPTIONS_H_
