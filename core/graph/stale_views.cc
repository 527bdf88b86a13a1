#include "core/graph/stale_views.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"

namespace vlpg {

void StaleViewOptions::validate() const {
  const OptionChecks checks("StaleViewOptions");
  checks.positive(same_place_radius_m, "same_place_radius_m");
  checks.require(same_place_heading_rad > 0.0 && same_place_heading_rad <= std::numbers::pi,
                 "same_place_heading_rad", same_place_heading_rad, "in (0, pi]");
  checks.require(stale_similarity > -1.0 && stale_similarity < 1.0, "stale_similarity",
                 stale_similarity, "in (-1, 1)");
}

std::vector<NodeId> stale_views(const PoseGraph& graph, const NodeInput& fresh,
                                const StaleViewOptions& options) {
  std::vector<NodeId> stale;
  if (!options.enabled) return stale;
  double norm2 = 0.0;
  for (const float v : fresh.embedding) norm2 += static_cast<double>(v) * v;
  const double inv = 1.0 / std::sqrt(norm2);
  std::vector<float> unit(fresh.embedding.size());
  for (std::size_t i = 0; i < unit.size(); ++i) {
    unit[i] = static_cast<float>(fresh.embedding[i] * inv);
  }
  for (const NodeId id :
       graph.nodes_within(fresh.pose.translation(), options.same_place_radius_m)) {
    const Node& node = graph.nodes()[*graph.row_of(id)];
    if (std::abs(angle_difference(node.pose.theta, fresh.pose.theta)) >
        options.same_place_heading_rad) {
      continue;  // Another view from the same spot: it shows another part of the room.
    }
    if (graph.similarity(id, unit) < options.stale_similarity) stale.push_back(id);
  }
  std::sort(stale.begin(), stale.end());
  return stale;
}

}  // namespace vlpg
