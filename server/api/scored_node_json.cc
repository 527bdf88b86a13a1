#include "server/api/scored_node_json.h"

#include "server/api/pose_json.h"

namespace vlpg::server {

nlohmann::json scored_node_json(const ScoredNode& node) {
  return {{"id", node.id},
          {"pose", pose_json(node.pose)},
          {"similarity", node.similarity},
          {"probability", node.probability}};
}

}  // namespace vlpg::server
