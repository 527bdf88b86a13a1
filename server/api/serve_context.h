#ifndef VLPG_SERVER_API_SERVE_CONTEXT_H_
#define VLPG_SERVER_API_SERVE_CONTEXT_H_

#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "server/http/json_log.h"
#include "server/http/metrics_registry.h"
#include "server/http/router.h"
#include "server/http/stream_hub.h"
#include "server/service/graph_service.h"
#include "server/service/serve_options.h"

namespace vlpg::server {

// What the endpoints of `vlpg-nav serve` share. Built once by run_serve() before the server
// starts; every member outlives the server's threads.
struct ServeContext {
  const ServeOptions& options;
  http::JsonLog& log;
  http::MetricsRegistry& metrics;
  std::shared_ptr<http::StreamHub> hub;
  GraphService& graph;
  // Called in order on SIGINT/SIGTERM with the reason ("SIGTERM", ...), after the listener
  // stopped accepting and before the stream is closed and the store checkpointed (e.g. to
  // record missions in flight as aborted). Register before the server runs.
  std::vector<std::function<void(std::string_view reason)>> shutdown_hooks;
};

// Endpoint groups; each registers its routes on 'router' (README "API").
void register_system_routes(http::Router& router, ServeContext& context);     // healthz, metrics
void register_graph_routes(http::Router& router, ServeContext& context);      // /api/v1/graph...
void register_viewpoint_routes(http::Router& router, ServeContext& context);  // /api/v1/viewpoints
void register_map_routes(http::Router& router, ServeContext& context);        // /api/v1/map...

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_SERVE_CONTEXT_H_
