#ifndef VLPG_SERVER_API_VIEWPOINT_QUERY_JSON_H_
#define VLPG_SERVER_API_VIEWPOINT_QUERY_JSON_H_

#include <nlohmann/json.hpp>
#include <string>

#include "core/graph/viewpoint_query.h"

namespace vlpg::server {

// One scored node of a viewpoint query, as POST /api/v1/viewpoints and `vlpg-nav query --json`
// print it: {"id", "pose": {"x", "y", "theta"}, "similarity", "probability"}.
nlohmann::json scored_node_json(const ScoredNode& node);

// The answer to a viewpoint query for 'object' with top 'k', its clusters and noise those at or
// above 'min_probability' already: the one shape of POST /api/v1/viewpoints and `vlpg-nav query
// --json`. "found" is false and "message" says "... not found in the graph" when no cluster is
// left (a word the encoder does not know, or an object no view shows).
nlohmann::json viewpoint_result_json(const std::string& object, int k, double min_probability,
                                     const ViewpointQueryResult& result);

// "\"<object>\" not found in the graph": what a query or mission without a cluster says.
std::string not_found_in_graph(const std::string& object);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_VIEWPOINT_QUERY_JSON_H_
