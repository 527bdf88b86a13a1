#include <string>

#include "server/api/serve_context.h"
#include "server/cli/version.h"
#include "server/http/stream_topic.h"

namespace vlpg::server {

void register_system_routes(http::Router& router, ServeContext& context) {
  http::MetricsRegistry& metrics = context.metrics;
  GraphService& graph = context.graph;
  const std::shared_ptr<http::StreamHub> hub = context.hub;
  metrics.gauge_callback("vlpg_graph_nodes", "Live nodes of the pose graph in memory.",
                         [&graph] { return static_cast<double>(graph.size()); });
  metrics.gauge_callback("vlpg_ws_clients", "Connected stream clients (dashboard and Foxglove).",
                         [hub] { return static_cast<double>(hub->clients()); });
  for (std::size_t i = 0; i < http::kStreamTopicCount; ++i) {
    const auto topic = static_cast<http::StreamTopic>(i);
    if (!http::is_latest_only(topic)) continue;
    metrics.counter_callback(
        "vlpg_ws_dropped_messages_total",
        "Latest-only stream messages replaced by a newer one before a client was sent them.",
        [hub, topic] { return static_cast<double>(hub->dropped(topic)); },
        {{"topic", http::to_string(topic)}});
  }
  metrics.counter_callback("vlpg_ws_closed_too_far_behind_total",
                           "Stream clients closed with 4008 because their event queue overflowed.",
                           [hub] { return static_cast<double>(hub->closed_too_far_behind()); });
  metrics.counter_callback("vlpg_ws_messages_total", "Stream messages handed to clients.",
                           [hub] { return static_cast<double>(hub->published()); });
  metrics
      .gauge("vlpg_build_info", "Constant 1, labelled with the service version.",
             {{"version", version()}})
      .set(1.0);

  router.add("GET", "/healthz", http::RouteAccess::kRead, [](const http::RouteRequest&) {
    http::HttpResponse r;
    r.body = R"({"status":"ok"})";
    return r;
  });
  router.add("GET", "/metrics", http::RouteAccess::kRead, [&metrics](const http::RouteRequest&) {
    http::HttpResponse r;
    r.content_type = "text/plain; version=0.0.4; charset=utf-8";
    r.body = metrics.render();
    return r;
  });
}

}  // namespace vlpg::server
