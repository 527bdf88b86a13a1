#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/camera_model.h"
#include "core/perception/image_decode.h"
#include "server/api/error_mapping.h"
#include "server/api/pose_json.h"
#include "server/api/serve_context.h"
#include "server/api/world_labels_json.h"
#include "server/http/api_error.h"
#include "server/http/base64.h"
#include "server/http/json_body.h"

namespace vlpg::server {
namespace {

using http::ApiError;
using http::HttpResponse;
using http::RouteRequest;
using nlohmann::json;

constexpr std::int64_t kDefaultPageLimit = 100;
constexpr std::int64_t kMaxPageLimit = 1000;

json node_json(const Node& n) {
  return {{"id", n.id}, {"stamp", n.stamp_s}, {"pose", pose_json(n.pose)}};
}

const char* decision_name(InsertDecision d) {
  switch (d) {
    case InsertDecision::kInsertedNewPlace:
      return "new_place";
    case InsertDecision::kInsertedNovelView:
      return "novel_view";
    case InsertDecision::kRejectedRedundant:
      return "redundant";
  }
  return "?";
}

double wall_clock_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// 'labels': world_labels_json(); 'camera': {"hfov_deg", "range_m"} of the FOVs drawn.
HttpResponse summary(GraphService& graph, const json& labels, const json& camera) {
  const GraphSummary s = graph.summary();
  return http::json_response(200, {{"site", s.site},
                                   {"camera", camera},
                                   {"objects", labels["objects"]},
                                   {"rooms", labels["rooms"]},
                                   {"encoder_id", s.encoder_id},
                                   {"dim", s.dim},
                                   {"nodes", s.nodes},
                                   {"edges", s.edges},
                                   {"revision", s.revision},
                                   {"novelty_eps", s.novelty_eps}});
}

HttpResponse list_nodes(GraphService& graph, const RouteRequest& request) {
  const auto offset = http::query_integer(request, "offset", 0, 0, INT64_MAX);
  const auto limit = http::query_integer(request, "limit", kDefaultPageLimit, 1, kMaxPageLimit);
  const auto [nodes, total] =
      graph.nodes(static_cast<std::size_t>(offset), static_cast<std::size_t>(limit));
  json items = json::array();
  for (const Node& n : nodes) items.push_back(node_json(n));
  return http::json_response(
      200, {{"total", total}, {"offset", offset}, {"limit", limit}, {"nodes", items}});
}

HttpResponse get_node(GraphService& graph, const RouteRequest& request) {
  const std::int64_t id = http::id_param(request, "id");
  const auto node = graph.node(id);
  if (!node) throw ApiError(404, "not_found", "no live node " + std::to_string(id), "id");
  json body = node_json(node->first);
  body["embedding"] = node->second;
  return http::json_response(200, body);
}

// The node's embedding: given ("embedding"), or the robot's camera frame ("jpeg", base64)
// embedded by the graph's encoder when it embeds images (CLIP).
std::vector<float> node_embedding(const GraphService& graph, const json& body) {
  const json* given = http::optional(body, "embedding");
  const json* jpeg = http::optional(body, "jpeg");
  if ((given == nullptr) == (jpeg == nullptr)) {
    throw ApiError(400, given ? "invalid_value" : "missing_field",
                   "give exactly one of embedding and jpeg", given ? "jpeg" : "embedding");
  }
  if (given) return http::embedding_value(*given, "embedding", graph.dim());
  if (!graph.embeds_images()) {
    throw ApiError(
        422, "no_image_encoder",
        "the service's encoder (" + graph.encoder_id() +
            ") cannot embed images; start it with --perception clip, or post an embedding",
        "jpeg");
  }
  const auto bytes = http::base64_decode(http::string_value(*jpeg, "jpeg"));
  if (!bytes) throw ApiError(422, "invalid_value", "jpeg is not valid base64", "jpeg");
  cv::Mat image;
  try {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes->data());
    image = decode_image({data, bytes->size()});
  } catch (const ImageDecodeError& e) {
    throw ApiError(422, "invalid_image", std::string("jpeg: ") + e.what(), "jpeg");
  }
  return graph.embed_image(image);
}

HttpResponse insert_node(GraphService& graph, const RouteRequest& request) {
  const json body = http::parse_object_body(request.http);
  http::expect_object(body, "", {"pose", "embedding", "jpeg", "stamp"});
  NodeInput input;
  input.pose = http::pose_value(http::required(body, "pose", ""), "pose");
  const std::vector<float> embedding = node_embedding(graph, body);
  input.embedding = embedding;
  const json* stamp = http::optional(body, "stamp");
  input.stamp_s = stamp ? http::finite_number(*stamp, "stamp") : wall_clock_s();
  InsertResult r;
  try {
    r = graph.insert_node(input);
  } catch (const GraphError& e) {
    throw to_api_error(e, e.code() == GraphErrorCode::kNonFinitePose ? "pose" : "embedding");
  } catch (const DbError& e) {
    throw to_api_error(e);
  }
  json out = {{"inserted", r.inserted()},
              {"decision", decision_name(r.decision)},
              {"max_similarity", r.max_similarity}};
  if (r.inserted()) {
    out["id"] = r.id;
  } else {
    out["similar_node"] = r.id;
    out["reason"] = "cosine similarity " + std::to_string(r.max_similarity) + " to node " +
                    std::to_string(r.id) + " is not below novelty_eps " +
                    std::to_string(graph.summary().novelty_eps);
  }
  return http::json_response(r.inserted() ? 201 : 200, out);
}

HttpResponse update_poses(GraphService& graph, const RouteRequest& request) {
  const json body = http::parse_object_body(request.http);
  http::expect_object(body, "", {"poses"});
  const json& list = http::required(body, "poses", "");
  if (!list.is_array()) throw ApiError(400, "invalid_type", "expected an array", "poses");
  std::vector<std::pair<NodeId, Pose2>> poses;
  poses.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "poses[" + std::to_string(i) + "]";
    http::expect_object(list[i], at, {"id", "pose"});
    const NodeId id = http::integer(http::required(list[i], "id", at), at + ".id", 1, INT64_MAX);
    poses.emplace_back(id, http::pose_value(http::required(list[i], "pose", at), at + ".pose"));
  }
  try {
    graph.update_poses(poses);
  } catch (const GraphError& e) {
    throw to_api_error(e, "poses");
  } catch (const DbError& e) {
    throw to_api_error(e, "poses");
  }
  return http::json_response(200,
                             {{"updated", poses.size()}, {"revision", graph.summary().revision}});
}

HttpResponse remove_node(GraphService& graph, const RouteRequest& request, bool retire) {
  const std::int64_t id = http::id_param(request, "id");
  bool done = false;
  try {
    done = retire ? graph.retire_node(id) : graph.delete_node(id);
  } catch (const DbError& e) {
    throw to_api_error(e, "id");
  }
  if (!done) throw ApiError(404, "not_found", "no live node " + std::to_string(id), "id");
  return http::json_response(200, {{retire ? "retired" : "deleted", id}});
}

}  // namespace

void register_graph_routes(http::Router& router, ServeContext& context) {
  GraphService& g = context.graph;
  const json labels = world_labels_json(g.world(), context.options.world);
  // The FOV the dashboard draws: the robot camera's angle, the query's range.
  const json camera = {{"hfov_deg", rad_to_deg(CameraOptions{}.hfov_rad)},
                       {"range_m", context.options.fov_range_m}};
  using http::RouteAccess;
  router.add("GET", "/api/v1/graph", RouteAccess::kRead,
             [&g, labels, camera](const RouteRequest&) { return summary(g, labels, camera); });
  router.add("GET", "/api/v1/graph/nodes", RouteAccess::kRead,
             [&g](const RouteRequest& r) { return list_nodes(g, r); });
  router.add("POST", "/api/v1/graph/nodes", RouteAccess::kMutating,
             [&g](const RouteRequest& r) { return insert_node(g, r); });
  router.add("GET", "/api/v1/graph/nodes/{id}", RouteAccess::kRead,
             [&g](const RouteRequest& r) { return get_node(g, r); });
  router.add("DELETE", "/api/v1/graph/nodes/{id}", RouteAccess::kMutating,
             [&g](const RouteRequest& r) { return remove_node(g, r, false); });
  router.add("POST", "/api/v1/graph/nodes/{id}/retire", RouteAccess::kMutating,
             [&g](const RouteRequest& r) { return remove_node(g, r, true); });
  router.add("PUT", "/api/v1/graph/poses", RouteAccess::kMutating,
             [&g](const RouteRequest& r) { return update_poses(g, r); });
}

}  // namespace vlpg::server
