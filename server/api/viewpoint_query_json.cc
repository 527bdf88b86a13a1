#include "server/api/viewpoint_query_json.h"

#include <algorithm>

#include "server/api/pose_json.h"

namespace vlpg::server {

nlohmann::json scored_node_json(const ScoredNode& node) {
  return {{"id", node.id},
          {"pose", pose_json(node.pose)},
          {"similarity", node.similarity},
          {"probability", node.probability}};
}

nlohmann::json viewpoint_result_json(const std::string& object, int k, double min_probability,
                                     const ViewpointQueryResult& r) {
  using nlohmann::json;
  double max_probability = 0.0;
  for (const ScoredNode& n : r.top_k) max_probability = std::max(max_probability, n.probability);
  json clusters = json::array();
  int rank = 1;
  for (const ViewpointCluster& c : r.clusters) {
    json members = json::array();
    for (const ScoredNode& m : c.members) members.push_back(scored_node_json(m));
    clusters.push_back({{"rank", rank++},
                        {"size", c.members.size()},
                        {"best_viewpoint", pose_json(c.best.pose)},
                        {"best_node", scored_node_json(c.best)},
                        {"confidence", c.confidence},
                        {"overlap_m2", c.overlap_m2},
                        {"members", members}});
  }
  json noise = json::array();
  for (const ScoredNode& n : r.noise) noise.push_back(scored_node_json(n));
  const bool found = !r.clusters.empty();
  return {{"object", object},
          {"k", k},
          {"min_probability", min_probability},
          {"max_probability", max_probability},
          {"top_k_size", r.top_k.size()},
          {"found", found},
          {"message", found ? json() : json(not_found_in_graph(object))},
          {"clusters", clusters},
          {"noise", noise}};
}

std::string not_found_in_graph(const std::string& object) {
  return "\"" + object + "\" not found in the graph";
}

}  // namespace vlpg::server
