#ifndef VLPG_CORE_GRAPH_VIEWPOINT_QUERY_H_
#define VLPG_CORE_GRAPH_VIEWPOINT_QUERY_H_

#include <span>
#include <string>
#include <vector>

#include "core/geometry/fov_rasterizer.h"
#include "core/graph/best_guess.h"
#include "core/graph/dbscan.h"
#include "core/graph/pose_graph.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

struct ViewpointQueryOptions {
  int top_k = 20;              // Nodes kept after scoring (paper Sec. III-B).
  double logit_scale = 100.0;  // CLIP's learned logit scale, applied before the softmax.
  DbscanOptions dbscan;        // On (x, y, cos t, sin t); eps in metres / unit-circle units.
  FovOptions fov;              // FOVs of eq. 4, clipped by the map.
  // Clusters whose best member's p(object) is below this, and noise nodes below it, are left
  // out of the result (top_k keeps them), in [0, 1]. With a word the graph has never seen
  // every node's p(object) is near 0 and the top k are only the least bad matches; 0 keeps all.
  double min_probability = 0.0;

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// The two prompts of paper eq. 3, embedded by the graph's encoder.
struct TextQuery {
  std::string encoder_id;                // Must equal the graph's encoder id.
  std::span<const float> object_prompt;  // "A photo of {object}".
  std::span<const float> other_prompt;   // "A photo of something else".
};

struct ScoredNode {
  NodeId id = 0;
  Pose2 pose;
  double similarity = 0.0;   // Cosine similarity to the object prompt.
  double probability = 0.0;  // Softmax over the two prompts, for the object prompt.
};

struct ViewpointCluster {
  std::vector<ScoredNode> members;  // Descending probability.
  ScoredNode best;                  // The best-guess viewpoint (eq. 4).
  double overlap_m2 = 0.0;          // Its FOV's overlap with the union of the others.
  // Share of the top-k's probability mass in this cluster, in [0, 1].
  double confidence = 0.0;
};

struct ViewpointQueryResult {
  std::vector<ScoredNode> top_k;           // Descending probability.
  std::vector<ViewpointCluster> clusters;  // Largest first (ties: higher confidence).
  std::vector<ScoredNode> noise;           // Top-k nodes in no cluster.
};

// Initial viewpoint guess (paper Sec. III-B): scores every node against the two prompts,
// keeps the top k, clusters them with DBSCAN and picks each cluster's best viewpoint.
class ViewpointQuery {
 public:
  // Keeps a reference to 'map', which must outlive the query object.
  ViewpointQuery(const OccupancyGrid& map, ViewpointQueryOptions options);

  // Throws GraphError kEncoderMismatch or kWrongDim for a query from another space.
  ViewpointQueryResult run(const PoseGraph& graph, const TextQuery& text);

 private:
  std::vector<ScoredNode> score_top_k(const PoseGraph& graph, const TextQuery& text) const;

  ViewpointQueryOptions options_;
  BestGuessSelector selector_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_GRAPH_VIEWPOINT_QUERY_H_
