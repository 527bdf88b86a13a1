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
  // Camera coverage looks at an unseen patch once, from the viewpoint facing its centre, and
  // gives the rest of it up: over a prior map with no frontiers a whole room can be one patch.
  // So when a round ends with nothing left, another starts over what is still unseen (the
  // graph's views and every view of the search marked seen), while the last round saw at least
  // this fraction of the free space more, in (0, 1].
  double min_round_gain = 0.02;
  // The search's own views are kept for the next round when the camera moved this far ...
  double view_spacing_m = 0.25;  // ... m, > 0,
  double view_turn_rad = 0.35;   // ... or turned this much, rad, > 0.

  // Throws std::invalid_argument naming the first field out of range (parts included).
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_OBJECT_SEARCH_OPTIONS_H_
