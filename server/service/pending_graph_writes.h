#ifndef VLPG_SERVER_SERVICE_PENDING_GRAPH_WRITES_H_
#define VLPG_SERVER_SERVICE_PENDING_GRAPH_WRITES_H_

#include <optional>
#include <span>
#include <vector>

#include "core/graph/pose_graph.h"
#include "db/graph_store.h"

namespace vlpg::server {

// Nodes (with their odometry edges) already inserted into a graph in memory and not yet
// persisted: written in one transaction per batch, one fsync per batch instead of per node.
class PendingGraphWrites {
 public:
  void add(const Node& node, std::span<const float> embedding, std::optional<Edge> edge);
  std::size_t size() const { return nodes_.size(); }

  // Persists the batch. When the nodes' transaction fails and 'graph' is given, removes the
  // batch's nodes from it too, so that memory never holds what the file does not; rethrows.
  void flush(GraphStore& store, GraphId graph_id, PoseGraph* graph = nullptr);

 private:
  std::vector<Node> nodes_;
  std::vector<std::vector<float>> embeddings_;
  std::vector<Edge> edges_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_PENDING_GRAPH_WRITES_H_
