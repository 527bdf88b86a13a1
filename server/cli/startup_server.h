#ifndef VLPG_SERVER_CLI_STARTUP_SERVER_H_
#define VLPG_SERVER_CLI_STARTUP_SERVER_H_

#include <atomic>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

#include "server/http/http_server.h"
#include "server/http/json_log.h"
#include "server/http/metrics_registry.h"
#include "server/http/router.h"
#include "server/http/stream_hub.h"

namespace vlpg::server {

// The port of `vlpg-nav serve` while the graph is opened (and, on a first start, explored):
// bound at once, so that a busy port fails before minutes of work, answering GET /healthz with
// 503 {"status": status()} and every other request with 503 until stop(). The service's own
// server then takes over its listening socket (duplicate_listener()).
class StartupServer {
 public:
  // Binds options.bind:options.port and serves on a thread of its own, logging nothing (its
  // "shutting down" would read as the service's). Throws std::runtime_error naming the
  // address when it cannot be bound.
  explicit StartupServer(http::HttpServerOptions options);
  ~StartupServer();
  StartupServer(const StartupServer&) = delete;
  StartupServer& operator=(const StartupServer&) = delete;

  unsigned short port() const { return port_; }
  // What /healthz says: "starting", then "exploring" during a first-start exploration.
  void set_status(std::string status);
  // A duplicate of the listening socket for the service's server (HttpServer::adopt), taken
  // before stop(): connections that arrive in between wait in the kernel's queue instead of
  // being refused. Owned by the caller.
  int duplicate_listener() const { return server_->duplicate_listener(); }
  // Stops serving and frees the port. Returns whether SIGINT or SIGTERM arrived meanwhile (the
  // service should then exit rather than serve). Idempotent.
  bool stop();

 private:
  http::HttpResponse health() const;

  std::ostream silent_{nullptr};
  http::JsonLog log_{silent_};
  mutable std::mutex mutex_;
  std::string status_ = "starting";
  http::Router router_{""};
  http::MetricsRegistry metrics_;
  std::shared_ptr<http::StreamHub> hub_;
  std::unique_ptr<http::HttpServer> server_;
  unsigned short port_ = 0;
  std::atomic<bool> signalled_{false};
  std::thread thread_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_STARTUP_SERVER_H_
