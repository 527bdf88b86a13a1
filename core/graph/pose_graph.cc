#include "core/graph/pose_graph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/graph/graph_error.h"
#include "core/graph/top_k.h"
#include "core/options/option_checks.h"

namespace vlpg {
namespace {

std::string pose_string(const Pose2& p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.theta) +
         ")";
}

// Returns 'embedding' scaled to unit norm (validated non-zero and finite beforehand).
std::vector<float> normalized(std::span<const float> embedding) {
  double norm2 = 0.0;
  for (const float v : embedding) norm2 += static_cast<double>(v) * v;
  const double inv = 1.0 / std::sqrt(norm2);
  std::vector<float> out(embedding.size());
  for (std::size_t i = 0; i < embedding.size(); ++i) {
    out[i] = static_cast<float>(embedding[i] * inv);
  }
  return out;
}

}  // namespace

void PoseGraphOptions::validate() const {
  const OptionChecks checks("PoseGraphOptions");
  if (encoder_id.empty()) checks.fail("encoder_id", "is empty");
  checks.require(dim > 0, "dim", dim, "> 0");
  checks.require(novelty_eps > -1.0 && novelty_eps <= 1.0, "novelty_eps", novelty_eps,
                 "in (-1, 1]");
  checks.positive(novelty_radius_m, "novelty_radius_m");
}

PoseGraph::PoseGraph(PoseGraphOptions options)
    : options_((options.validate(), std::move(options))),
      embeddings_(options_.dim, options_.precision),
      spatial_(options_.novelty_radius_m) {}

std::optional<std::size_t> PoseGraph::row_of(NodeId id) const {
  const auto it = row_by_id_.find(id);
  if (it == row_by_id_.end()) return std::nullopt;
  return it->second;
}

void PoseGraph::validate_input(const NodeInput& input) const {
  if (input.embedding.size() != static_cast<std::size_t>(options_.dim)) {
    throw GraphError(GraphErrorCode::kWrongDim,
                     "embedding has " + std::to_string(input.embedding.size()) +
                         " values, the graph's dim is " + std::to_string(options_.dim));
  }
  if (!input.pose.is_finite() || !std::isfinite(input.stamp_s)) {
    throw GraphError(GraphErrorCode::kNonFinitePose,
                     "pose " + pose_string(input.pose) + " or stamp " +
                         std::to_string(input.stamp_s) + " is not finite");
  }
  double norm2 = 0.0;
  for (std::size_t i = 0; i < input.embedding.size(); ++i) {
    const float v = input.embedding[i];
    if (!std::isfinite(v)) {
      throw GraphError(GraphErrorCode::kNonFiniteEmbedding,
                       "embedding[" + std::to_string(i) + "] is not finite");
    }
    norm2 += static_cast<double>(v) * v;
  }
  if (!(norm2 > 1e-24)) {
    throw GraphError(GraphErrorCode::kZeroEmbedding, "embedding has zero norm");
  }
}

InsertResult PoseGraph::test_novelty(const NodeInput& input) const {
  validate_input(input);
  InsertResult result;
  if (nodes_.empty()) {
    result.decision = InsertDecision::kInsertedNewPlace;
    return result;
  }
  const std::vector<float> query = normalized(input.embedding);
  // A place never seen from nearby is always new, whatever it looks like: eq. 2 alone would
  // drop a view of a new room that resembles one already mapped.
  std::vector<std::int64_t> nearby;
  spatial_.query_radius(
      input.pose.translation(), options_.novelty_radius_m,
      [this](std::int64_t id) { return nodes_[row_by_id_.at(id)].pose.translation(); }, nearby);
  if (nearby.empty()) {
    result.decision = InsertDecision::kInsertedNewPlace;
    return result;
  }
  result.max_similarity = -2.0;
  if (options_.novelty_global) {
    const std::vector<ScoredRow> best = top_k_dot(embeddings_, query, 1);
    result.max_similarity = best.front().score;
    result.id = nodes_[best.front().row].id;
  } else {
    std::vector<float> row(static_cast<std::size_t>(options_.dim));
    for (const std::int64_t id : nearby) {
      embeddings_.decode_row(row_by_id_.at(id), row);
      double dot = 0.0;
      for (std::size_t j = 0; j < row.size(); ++j) dot += static_cast<double>(row[j]) * query[j];
      if (dot > result.max_similarity) {
        result.max_similarity = dot;
        result.id = id;
      }
    }
  }
  // Paper eq. 2: novel when cos(q*, q) < eps for every compared node q.
  result.decision = result.max_similarity < options_.novelty_eps
                        ? InsertDecision::kInsertedNovelView
                        : InsertDecision::kRejectedRedundant;
  return result;
}

InsertResult PoseGraph::insert_if_novel(const NodeInput& input) {
  InsertResult result = test_novelty(input);
  if (result.inserted()) result.id = add_node(input);
  return result;
}

NodeId PoseGraph::add_node(const NodeInput& input, std::optional<NodeId> id) {
  validate_input(input);
  const NodeId new_id = id.value_or(next_id_);
  if (row_by_id_.contains(new_id)) {
    throw GraphError(GraphErrorCode::kDuplicateNode,
                     "node id " + std::to_string(new_id) + " already exists");
  }
  const std::size_t row = embeddings_.append(input.embedding);
  nodes_.push_back({new_id, input.stamp_s, input.pose});
  row_by_id_.emplace(new_id, row);
  spatial_.insert(new_id, input.pose.translation());
  next_id_ = std::max(next_id_, new_id + 1);
  return new_id;
}

void PoseGraph::add_edge(const Edge& edge) {
  for (const NodeId id : {edge.from, edge.to}) {
    if (!row_by_id_.contains(id)) {
      throw GraphError(GraphErrorCode::kUnknownNode,
                       "edge refers to unknown node " + std::to_string(id));
    }
  }
  if (!edge.relative.is_finite()) {
    throw GraphError(GraphErrorCode::kNonFinitePose,
                     "edge relative pose " + pose_string(edge.relative) + " is not finite");
  }
  edges_.push_back(edge);
}

void PoseGraph::update_poses(std::span<const std::pair<NodeId, Pose2>> poses) {
  for (const auto& [id, pose] : poses) {
    if (!row_by_id_.contains(id)) {
      throw GraphError(GraphErrorCode::kUnknownNode,
                       "pose update for unknown node " + std::to_string(id));
    }
    if (!pose.is_finite()) {
      throw GraphError(GraphErrorCode::kNonFinitePose,
                       "pose update for node " + std::to_string(id) + " is " + pose_string(pose));
    }
  }
  for (const auto& [id, pose] : poses) {
    Node& node = nodes_[row_by_id_.at(id)];
    spatial_.remove(id, node.pose.translation());
    node.pose = pose;
    spatial_.insert(id, pose.translation());
  }
}

std::vector<NodeId> PoseGraph::nodes_within(const Eigen::Vector2d& center, double radius_m) const {
  std::vector<std::int64_t> ids;
  spatial_.query_radius(
      center, radius_m,
      [this](std::int64_t id) { return nodes_[row_by_id_.at(id)].pose.translation(); }, ids);
  return {ids.begin(), ids.end()};
}

double PoseGraph::similarity(NodeId id, std::span<const float> unit) const {
  std::vector<float> row(static_cast<std::size_t>(options_.dim));
  embeddings_.decode_row(row_by_id_.at(id), row);
  double dot = 0.0;
  for (std::size_t j = 0; j < row.size(); ++j) dot += static_cast<double>(row[j]) * unit[j];
  return dot;
}

void PoseGraph::reserve(std::size_t nodes) {
  nodes_.reserve(nodes);
  embeddings_.reserve(nodes);
  row_by_id_.reserve(nodes);
}

bool PoseGraph::remove_node(NodeId id) {
  const auto it = row_by_id_.find(id);
  if (it == row_by_id_.end()) return false;
  const std::size_t row = it->second;
  spatial_.remove(id, nodes_[row].pose.translation());
  row_by_id_.erase(it);
  // Keep row i <-> nodes_[i]: the matrix moves its last row into 'row', so do the same.
  embeddings_.swap_remove(row);
  if (row != nodes_.size() - 1) {
    nodes_[row] = nodes_.back();
    row_by_id_[nodes_[row].id] = row;
  }
  nodes_.pop_back();
  std::erase_if(edges_, [id](const Edge& e) { return e.from == id || e.to == id; });
  return true;
}

}  // namespace vlpg
