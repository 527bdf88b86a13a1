#include "server/cli/lattice_survey_run.h"

#include <algorithm>

#include "server/service/pending_graph_writes.h"

namespace vlpg::server {
namespace {

// Nodes written per transaction: one fsync per batch instead of one per node.
constexpr std::size_t kBatchNodes = 128;

}  // namespace

SurveyStats survey_world(const World& world, const ColumnCamera& camera, const SimEncoder& encoder,
                         const LatticeSurveyOptions& lattice, GraphStore& store, GraphId graph_id,
                         PoseGraph& graph,
                         const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::vector<Pose2> poses = lattice_survey(world.map, lattice);
  SurveyStats stats;
  PendingGraphWrites pending;
  std::optional<Node> previous;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::vector<float> embedding = encoder.encode_view(camera.render_view(poses[i]), world, i + 1);
    const NodeInput input{0.1 * static_cast<double>(i), poses[i], embedding};
    ++stats.viewpoints;
    if (graph.test_novelty(input).inserted()) {
      const NodeId id = graph.add_node(input);
      const Node node = graph.nodes()[*graph.row_of(id)];
      std::optional<Edge> edge;
      if (previous) {
        edge = Edge{previous->id, id, previous->pose.inverse().compose(node.pose)};
        graph.add_edge(*edge);
      }
      pending.add(node, embedding, edge);
      previous = node;
      ++stats.inserted;
    }
    if (pending.size() >= kBatchNodes || i + 1 == poses.size()) {
      pending.flush(store, graph_id, &graph);
    }
    if (progress && (i % 256 == 0 || i + 1 == poses.size())) progress(i + 1, poses.size());
  }
  return stats;
}

}  // namespace vlpg::server
