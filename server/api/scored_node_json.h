#ifndef VLPG_SERVER_API_SCORED_NODE_JSON_H_
#define VLPG_SERVER_API_SCORED_NODE_JSON_H_

#include <nlohmann/json.hpp>

#include "core/graph/viewpoint_query.h"

namespace vlpg::server {

// One scored node of a viewpoint query, as POST /api/v1/viewpoints and `vlpg-nav query --json`
// print it: {"id", "pose": {"x", "y", "theta"}, "similarity", "probability"}.
nlohmann::json scored_node_json(const ScoredNode& node);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_SCORED_NODE_JSON_H_
