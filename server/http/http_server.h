#ifndef VLPG_SERVER_HTTP_HTTP_SERVER_H_
#define VLPG_SERVER_HTTP_HTTP_SERVER_H_

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "server/http/http_server_options.h"
#include "server/http/json_log.h"
#include "server/http/metrics_registry.h"
#include "server/http/router.h"
#include "server/http/stream_hub.h"

namespace vlpg::server::http {

// The HTTP/WebSocket front end: an acceptor, sessions on per-connection strands and a pool of
// I/O threads. Asio and Beast stay behind this header.
struct UpgradedConnection;  // websocket_upgrade.h: the socket and its upgrade request.

// Takes over a connection upgraded to WebSocket at a registered path; runs on the
// connection's strand and must not throw.
using UpgradeHandler = std::function<void(UpgradedConnection&& connection)>;

class HttpServer {
 public:
  // 'router', 'metrics' and 'log' must outlive the server; register routes before listen().
  HttpServer(HttpServerOptions options, const Router& router, MetricsRegistry& metrics,
             std::shared_ptr<StreamHub> hub, JsonLog& log);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Hands WebSocket upgrades of 'path' to 'handler' (e.g. the robot link), besides the
  // built-in dashboard stream at options.stream_path. kMutating paths answer 401 to an upgrade
  // without the router's bearer token. Call before listen(); throws std::invalid_argument for
  // a path registered twice.
  void add_websocket_endpoint(std::string path, RouteAccess access, UpgradeHandler handler);

  // Binds and listens; returns the bound port (the chosen one when options.port is 0).
  // Throws std::runtime_error naming the address when it cannot be bound.
  unsigned short listen();
  // Serves on 'native_listener' instead of binding: a socket listening on options.bind that
  // another server handed over (duplicate_listener()), so clients never find the port closed
  // between the two. Takes ownership. Returns its port; throws std::runtime_error.
  unsigned short adopt(int native_listener);
  // A duplicate of the listening socket for adopt() by the next server, owned by the caller.
  // Call after listen(); throws std::logic_error before, std::runtime_error on failure.
  int duplicate_listener() const;

  // Serves on options.io_threads threads (the caller's among them) until SIGINT or SIGTERM
  // arrives or stop() is called. Then stops accepting, calls 'on_stop' with the reason
  // ("SIGTERM", "SIGINT", "stop()"), closes the stream's sessions with 1001, waits up to
  // shutdown_grace for their close handshakes and returns once every thread has finished.
  void run(const std::function<void(std::string_view reason)>& on_stop);

  // Ends run() as a signal would; thread-safe.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_HTTP_SERVER_H_
