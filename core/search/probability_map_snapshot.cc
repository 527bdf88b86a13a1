#include "core/search/probability_map_snapshot.h"

#include <cstddef>

namespace vlpg {

ProbabilityMapSnapshot snapshot_of(const ProbabilityMap& map, const OccupancyGrid& window) {
  ProbabilityMapSnapshot snapshot;
  snapshot.width = map.width();
  snapshot.height = map.height();
  snapshot.resolution_m = window.resolution();
  snapshot.origin = window.origin();
  snapshot.p_l.resize(map.p_nl_values().size());
  for (std::size_t i = 0; i < snapshot.p_l.size(); ++i) {
    snapshot.p_l[i] = 1.0f - map.p_nl_values()[i];
  }
  return snapshot;
}

}  // namespace vlpg
