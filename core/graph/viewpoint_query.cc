#include "core/graph/viewpoint_query.h"

#include <algorithm>
#include <cmath>

#include "core/graph/graph_error.h"
#include "core/graph/top_k.h"
#include "core/options/option_checks.h"

namespace vlpg {
namespace {

std::vector<double> unit(std::span<const float> v) {
  double norm2 = 0.0;
  for (const float x : v) norm2 += static_cast<double>(x) * x;
  if (!(norm2 > 0.0) || !std::isfinite(norm2)) {
    throw GraphError(GraphErrorCode::kZeroEmbedding, "text embedding is zero or not finite");
  }
  const double inv = 1.0 / std::sqrt(norm2);
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i] * inv;
  return out;
}

double dot(std::span<const float> a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

void ViewpointQueryOptions::validate() const {
  const OptionChecks checks("ViewpointQueryOptions");
  checks.require(top_k >= 1, "top_k", top_k, ">= 1");
  checks.positive(logit_scale, "logit_scale");
  checks.require(min_probability >= 0.0 && min_probability <= 1.0, "min_probability",
                 min_probability, "in [0, 1]");
  dbscan.validate();
  fov.validate();
}

ViewpointQuery::ViewpointQuery(const OccupancyGrid& map, ViewpointQueryOptions options)
    : options_((options.validate(), options)), selector_(map, options_.fov) {}

std::vector<ScoredNode> ViewpointQuery::score_top_k(const PoseGraph& graph,
                                                    const TextQuery& text) const {
  if (text.encoder_id != graph.options().encoder_id) {
    throw GraphError(GraphErrorCode::kEncoderMismatch, "query from encoder '" + text.encoder_id +
                                                           "' on a graph of encoder '" +
                                                           graph.options().encoder_id + "'");
  }
  const auto dim = static_cast<std::size_t>(graph.options().dim);
  if (text.object_prompt.size() != dim || text.other_prompt.size() != dim) {
    throw GraphError(GraphErrorCode::kWrongDim,
                     "text embeddings must have " + std::to_string(dim) + " values");
  }
  const std::vector<double> object = unit(text.object_prompt);
  const std::vector<double> other = unit(text.other_prompt);
  // The softmax over the two prompts is a sigmoid of scale * (s_object - s_other), monotonic
  // in e . (t_object - t_other): one scan over the matrix ranks the nodes exactly.
  std::vector<float> difference(dim);
  for (std::size_t i = 0; i < dim; ++i) difference[i] = static_cast<float>(object[i] - other[i]);
  const std::vector<ScoredRow> best =
      top_k_dot(graph.embeddings(), difference, static_cast<std::size_t>(options_.top_k));

  std::vector<ScoredNode> scored;
  scored.reserve(best.size());
  std::vector<float> row(dim);
  for (const ScoredRow& r : best) {
    graph.embeddings().decode_row(r.row, row);
    const double s_object = dot(row, object);
    const double s_other = dot(row, other);
    const double p = 1.0 / (1.0 + std::exp(-options_.logit_scale * (s_object - s_other)));
    const Node& node = graph.nodes()[r.row];
    scored.push_back({node.id, node.pose, s_object, p});
  }
  return scored;
}

ViewpointQueryResult ViewpointQuery::run(const PoseGraph& graph, const TextQuery& text) {
  ViewpointQueryResult result;
  result.top_k = score_top_k(graph, text);
  if (result.top_k.empty()) return result;

  std::vector<Eigen::Vector4d> points;
  points.reserve(result.top_k.size());
  double total_probability = 0.0;
  for (const ScoredNode& n : result.top_k) {
    points.push_back(n.pose.to_xycs());
    total_probability += n.probability;
  }
  const std::vector<int> labels = dbscan(points, options_.dbscan);
  const int cluster_count =
      labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  result.clusters.resize(static_cast<std::size_t>(cluster_count));
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == kDbscanNoise) {
      result.noise.push_back(result.top_k[i]);
    } else {
      result.clusters[static_cast<std::size_t>(labels[i])].members.push_back(result.top_k[i]);
    }
  }
  std::vector<Pose2> poses;
  for (ViewpointCluster& cluster : result.clusters) {
    poses.clear();
    double mass = 0.0;
    for (const ScoredNode& n : cluster.members) {
      poses.push_back(n.pose);
      mass += n.probability;
    }
    const BestGuess guess = selector_.select(poses);
    cluster.best = cluster.members[guess.index];
    cluster.overlap_m2 = guess.overlap_m2;
    cluster.confidence = total_probability > 0.0 ? mass / total_probability : 0.0;
  }
  std::stable_sort(result.clusters.begin(), result.clusters.end(),
                   [](const ViewpointCluster& a, const ViewpointCluster& b) {
                     if (a.members.size() != b.members.size()) {
                       return a.members.size() > b.members.size();
                     }
                     return a.confidence > b.confidence;
                   });
  const double floor = options_.min_probability;
  std::erase_if(result.clusters, [floor](const ViewpointCluster& c) {
    return c.members.front().probability < floor;  // Members are in descending probability.
  });
  std::erase_if(result.noise, [floor](const ScoredNode& n) { return n.probability < floor; });
  return result;
}

}  // namespace vlpg
