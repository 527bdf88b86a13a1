#ifndef VLPG_DB_STORE_TYPES_H_
#define VLPG_DB_STORE_TYPES_H_

#include <compare>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/graph/pose_graph.h"

namespace vlpg {

// Row id of a site (one home). Distinct types so a site is never passed as a graph.
struct SiteId {
  std::int64_t value = 0;
  friend auto operator<=>(const SiteId&, const SiteId&) = default;
};

// Row id of a graph (one per site and encoder).
struct GraphId {
  std::int64_t value = 0;
  friend auto operator<=>(const GraphId&, const GraphId&) = default;
};

// What a graph row says about the graph.
struct GraphInfo {
  GraphId id;
  SiteId site;
  std::string encoder_id;  // Every node's embedding is in this space...
  int dim = 0;             // ...and has this many values.
};

// One node to write: its id, stamp and pose, and its raw (not necessarily normalized)
// embedding, which must outlive the call that writes it.
struct NodeWrite {
  Node node;
  std::span<const float> embedding;
};

// One node as stored, retired or not, with its embedding exactly as written.
struct StoredNode {
  Node node;
  std::vector<float> embedding;
  bool retired = false;
  // Retired as stale by a fresh view of the same place (StaleViewOptions): that view's node and
  // its stamp; nullopt for nodes retired otherwise, or live.
  std::optional<NodeId> replaced_by;
  std::optional<double> retired_at_s;
};

}  // namespace vlpg

#endif  // VLPG_DB_STORE_TYPES_H_
