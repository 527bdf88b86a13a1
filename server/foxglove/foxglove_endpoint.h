#ifndef VLPG_SERVER_FOXGLOVE_FOXGLOVE_ENDPOINT_H_
#define VLPG_SERVER_FOXGLOVE_FOXGLOVE_ENDPOINT_H_

#include <memory>

#include "server/foxglove/foxglove_bridge.h"
#include "server/http/http_server.h"
#include "server/http/json_log.h"
#include "server/service/graph_service.h"
#include "server/service/serve_options.h"

namespace vlpg::server::foxglove {

// Where Foxglove connects: ws://host:port/api/v1/foxglove.
inline constexpr const char* kFoxglovePath = "/api/v1/foxglove";

// The bridge of `vlpg-nav serve`: it reads the map, the nodes and the query scores from
// 'graph' and takes its limits from 'options' (the dashboard stream's). 'graph' and 'log' must
// outlive it. Pass it to StreamHub::add_observer().
std::shared_ptr<FoxgloveBridge> make_foxglove_bridge(const ServeOptions& options,
                                                     GraphService& graph, http::JsonLog& log);

// Serves the Foxglove WebSocket protocol at kFoxglovePath on 'server' (before listen()): read
// only like the dashboard stream, with its message size limit and idle timeout.
void add_foxglove_endpoint(http::HttpServer& server, std::shared_ptr<FoxgloveBridge> bridge,
                           const ServeOptions& options);

}  // namespace vlpg::server::foxglove

#endif  // VLPG_SERVER_FOXGLOVE_FOXGLOVE_ENDPOINT_H_
