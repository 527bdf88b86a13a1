#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "server/api/error_mapping.h"
#include "server/api/pose_json.h"
#include "server/api/scored_node_json.h"
#include "server/api/serve_context.h"
#include "server/http/api_error.h"
#include "server/http/json_body.h"

namespace vlpg::server {
namespace {

using http::ApiError;
using nlohmann::json;

constexpr std::size_t kMaxObjectBytes = 200;

// 'r' as queried: its clusters and noise are those at or above 'min_probability' already.
json result_json(const std::string& object, int k, double min_probability,
                 const ViewpointQueryResult& r) {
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
  return {{"object", object},
          {"k", k},
          {"min_probability", min_probability},
          {"max_probability", max_probability},
          {"top_k_size", r.top_k.size()},
          {"clusters", clusters},
          {"noise", noise}};
}

http::HttpResponse viewpoints(ServeContext& context, const http::RouteRequest& request) {
  const json body = http::parse_object_body(request.http);
  http::expect_object(body, "", {"object", "k", "min_probability"});
  std::string object = http::string_value(http::required(body, "object", ""), "object");
  const auto first = object.find_first_not_of(" \t\r\n");
  object = first == std::string::npos
               ? ""
               : object.substr(first, object.find_last_not_of(" \t\r\n") - first + 1);
  if (object.empty() || object.size() > kMaxObjectBytes) {
    throw ApiError(422, "invalid_value",
                   "object must be 1.." + std::to_string(kMaxObjectBytes) + " bytes of UTF-8",
                   "object");
  }
  const json* k_json = http::optional(body, "k");
  const int k = k_json ? static_cast<int>(http::integer(*k_json, "k", 1, context.options.max_k))
                       : context.options.top_k;
  ViewpointQueryOptions options = context.graph.query_options();
  options.top_k = k;
  if (const json* p_json = http::optional(body, "min_probability")) {
    options.min_probability = http::finite_number(*p_json, "min_probability");
  }
  if (options.min_probability < 0.0 || options.min_probability > 1.0) {
    throw ApiError(422, "invalid_value", "min_probability must be in [0, 1]", "min_probability");
  }
  try {
    return http::json_response(
        200, result_json(object, k, options.min_probability, context.graph.query(object, options)));
  } catch (const GraphError& e) {
    throw to_api_error(e);
  }
}

}  // namespace

void register_viewpoint_routes(http::Router& router, ServeContext& context) {
  router.add("POST", "/api/v1/viewpoints", http::RouteAccess::kRead,
             [&context](const http::RouteRequest& r) { return viewpoints(context, r); });
}

}  // namespace vlpg::server
