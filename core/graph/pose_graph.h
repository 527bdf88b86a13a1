#ifndef VLPG_CORE_GRAPH_POSE_GRAPH_H_
#define VLPG_CORE_GRAPH_POSE_GRAPH_H_

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/graph/embedding_matrix.h"
#include "core/graph/spatial_hash.h"

namespace vlpg {

using NodeId = std::int64_t;

struct PoseGraphOptions {
  // Embedding space of every node: the Encoder::id() of the encoder that made them, required.
  // No default names one, since an id pins an encoder's options and vocabulary (SimEncoder's
  // are "sim-concept-v2/d<dim>/s<seed>/<digest>"); queries under another id are refused.
  std::string encoder_id;
  int dim = 512;  // Embedding length.
  EmbeddingPrecision precision = EmbeddingPrecision::kFloat32;
  // Paper eq. 2: a view is novel when its cosine similarity to the compared nodes is < eps.
  // 0.995 gives ~1500 nodes per 100 m^2 in frontier exploration at 0.1 s per view (the paper:
  // ~2000 nodes for a 10 m x 10 m house, Sec. III-A); 0.98 gave ~730, too few to cluster.
  double novelty_eps = 0.995;
  // When true, compare against every node (eq. 2 as written, O(N)); when false, only
  // against nodes within 'novelty_radius_m' (O(neighbours)), the default for large graphs.
  bool novelty_global = false;
  // Metres. A view with no node this close is always inserted (a place never seen from here).
  double novelty_radius_m = 1.0;

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

struct Node {
  NodeId id = 0;
  double stamp_s = 0.0;  // Seconds since the epoch (or simulation start).
  Pose2 pose;            // In the map frame.
};

struct Edge {
  NodeId from = 0;
  NodeId to = 0;
  Pose2 relative;  // Odometry: pose of 'to' in the frame of 'from'.
};

struct NodeInput {
  double stamp_s = 0.0;
  Pose2 pose;
  std::span<const float> embedding;
};

enum class InsertDecision { kInsertedNewPlace, kInsertedNovelView, kRejectedRedundant };

struct InsertResult {
  InsertDecision decision = InsertDecision::kRejectedRedundant;
  NodeId id = 0;                // The new node, or the most similar node when rejected.
  double max_similarity = 0.0;  // Highest cosine similarity among the compared nodes.
  bool inserted() const { return decision != InsertDecision::kRejectedRedundant; }
};

// The visual-language pose graph (paper Sec. III-A): poses with the unit-norm VL embedding
// of the camera view from each, odometry edges, and a contiguous N x D embedding matrix.
// Row i of embeddings() belongs to nodes()[i]; every mutation keeps that pairing.
class PoseGraph {
 public:
  explicit PoseGraph(PoseGraphOptions options);

  const PoseGraphOptions& options() const { return options_; }
  std::size_t size() const { return nodes_.size(); }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Edge>& edges() const { return edges_; }
  const EmbeddingMatrix& embeddings() const { return embeddings_; }
  std::optional<std::size_t> row_of(NodeId id) const;

  // Validates 'input' (throws GraphError) and checks that it would be inserted (eq. 2)
  // without inserting it.
  InsertResult test_novelty(const NodeInput& input) const;
  // Inserts 'input' when test_novelty() says so; the new node gets the next free id.
  InsertResult insert_if_novel(const NodeInput& input);
  // Inserts unconditionally (restoring from storage, or a robot's explicit node), with 'id'
  // or the next free id. Throws GraphError on bad input or a duplicate id.
  NodeId add_node(const NodeInput& input, std::optional<NodeId> id = std::nullopt);
  void add_edge(const Edge& edge);  // Throws GraphError kUnknownNode.
  // Replaces the poses of the listed nodes (a SLAM back end re-optimized them); embeddings
  // stay attached to their nodes. All-or-nothing: throws GraphError before changing anything.
  void update_poses(std::span<const std::pair<NodeId, Pose2>> poses);
  // Removes a node, its edges and its embedding row; returns false if 'id' is unknown.
  bool remove_node(NodeId id);

  // The nodes whose pose lies within 'radius_m' of 'center' (any order).
  std::vector<NodeId> nodes_within(const Eigen::Vector2d& center, double radius_m) const;
  // The cosine similarity of node 'id''s embedding to the unit vector 'unit' (length dim()).
  double similarity(NodeId id, std::span<const float> unit) const;

  // Reserves room for 'nodes' nodes (loading from storage knows the count up front).
  void reserve(std::size_t nodes);

  // Checks 'input' against the graph's dim/finiteness; throws GraphError.
  void validate_input(const NodeInput& input) const;

 private:
  PoseGraphOptions options_;
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  EmbeddingMatrix embeddings_;
  std::unordered_map<NodeId, std::size_t> row_by_id_;
  SpatialHash spatial_;
  NodeId next_id_ = 1;
};

}  // namespace vlpg

#endif  // VLPG_CORE_GRAPH_POSE_GRAPH_H_
