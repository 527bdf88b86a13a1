#ifndef VLPG_CORE_GRAPH_STALE_VIEWS_H_
#define VLPG_CORE_GRAPH_STALE_VIEWS_H_

#include <vector>

#include "core/graph/pose_graph.h"

namespace vlpg {

// When a fresh view of a place says its stored views are out of date (an object moved, a door
// closed): a stored node is a view of the same place when its camera stood within
// 'same_place_radius_m' and 'same_place_heading_rad' of the fresh one, and it is stale when its
// embedding's cosine similarity to the fresh view is below 'stale_similarity'. In the default
// house, views 0.1 m and 5 degrees apart of an unchanged scene scored 0.98-1.00 (CLIP, shipped
// model) and 0.93-0.99 (simulated encoder: its noise); with the sofa and coffee table moved
// 1.2 m, 0.85-0.87 and 0.75-0.76 (docs/robot_link.md). Eq. 2's novelty_eps (0.995) is a much
// finer cut, made to thin out redundant views, not to say that a scene changed.
struct StaleViewOptions {
  bool enabled = true;                   // Off: views are only ever added (the paper's graph).
  double same_place_radius_m = 0.3;      // m, > 0.
  double same_place_heading_rad = 0.26;  // rad (15 degrees), in (0, pi].
  double stale_similarity = 0.9;         // Cosine, in (-1, 1); below novelty_eps.

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// The nodes of 'graph' that 'fresh' (validated by the caller) shows to be stale, by ascending
// id; none when !options.enabled.
std::vector<NodeId> stale_views(const PoseGraph& graph, const NodeInput& fresh,
                                const StaleViewOptions& options);

}  // namespace vlpg

#endif  // VLPG_CORE_GRAPH_STALE_VIEWS_H_
