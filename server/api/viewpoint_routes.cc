#include <nlohmann/json.hpp>
#include <string>

#include "server/api/error_mapping.h"
#include "server/api/serve_context.h"
#include "server/api/viewpoint_query_json.h"
#include "server/http/api_error.h"
#include "server/http/json_body.h"

namespace vlpg::server {
namespace {

using http::ApiError;
using nlohmann::json;

constexpr std::size_t kMaxObjectBytes = 200;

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
    return http::json_response(200, viewpoint_result_json(object, k, options.min_probability,
                                                          context.graph.query(object, options)));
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
