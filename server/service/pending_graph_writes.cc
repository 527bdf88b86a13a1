#include "server/service/pending_graph_writes.h"

namespace vlpg::server {

void PendingGraphWrites::add(const Node& node, std::span<const float> embedding,
                             std::optional<Edge> edge) {
  nodes_.push_back(node);
  embeddings_.emplace_back(embedding.begin(), embedding.end());
  if (edge) edges_.push_back(*edge);
}

void PendingGraphWrites::flush(GraphStore& store, GraphId graph_id, PoseGraph* graph) {
  std::vector<NodeWrite> batch;
  batch.reserve(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) batch.push_back({nodes_[i], embeddings_[i]});
  try {
    store.insert_nodes(graph_id, batch);
  } catch (...) {
    if (graph != nullptr) {
      for (const Node& n : nodes_) graph->remove_node(n.id);
    }
    throw;
  }
  store.insert_edges(graph_id, edges_);
  nodes_.clear();
  embeddings_.clear();
  edges_.clear();
}

}  // namespace vlpg::server
