#include "server/foxglove/foxglove_endpoint.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "server/foxglove/foxglove_session.h"
#include "server/http/websocket_upgrade.h"

namespace vlpg::server::foxglove {

std::shared_ptr<FoxgloveBridge> make_foxglove_bridge(const ServeOptions& options,
                                                     GraphService& graph, http::JsonLog& log) {
  FoxgloveBridge::Hooks hooks;
  hooks.map = [&graph] { return graph.map(); };
  hooks.nodes = [&graph] { return graph.nodes(0, std::numeric_limits<std::size_t>::max()).first; };
  hooks.scores = [&graph, k = options.top_k](const std::string& object) {
    std::unordered_map<NodeId, double> scores;
    for (const ScoredNode& n : graph.query(object, k).top_k) scores[n.id] = n.probability;
    return scores;
  };
  FoxgloveBridgeOptions bridge;
  bridge.event_queue_limit = options.ws_event_queue_limit;
  bridge.viewpoint.range_m = options.fov_range_m;
  return std::make_shared<FoxgloveBridge>(std::move(hooks), bridge, log);
}

void add_foxglove_endpoint(http::HttpServer& server, std::shared_ptr<FoxgloveBridge> bridge,
                           const ServeOptions& options) {
  http::WsConnectionOptions session;
  session.read_message_max_bytes = options.ws_message_max_bytes;
  session.idle_timeout =
      std::chrono::seconds(static_cast<long>(std::max(1.0, options.ws_idle_timeout_s)));
  session.validate();
  server.add_websocket_endpoint(
      kFoxglovePath, http::RouteAccess::kRead,
      [bridge = std::move(bridge), session](http::UpgradedConnection&& connection) {
        std::make_shared<FoxgloveSession>(std::move(connection.socket), bridge, session)
            ->run(std::move(connection.request));
      });
}

}  // namespace vlpg::server::foxglove
