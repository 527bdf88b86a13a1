#ifndef VLPG_SERVER_HTTP_HTTP_SERVER_OPTIONS_H_
#define VLPG_SERVER_HTTP_HTTP_SERVER_OPTIONS_H_

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace vlpg::server::http {

struct HttpServerOptions {
  std::string bind = "127.0.0.1";              // Listening address (IPv4 or IPv6 literal).
  unsigned short port = 8080;                  // 0 picks an ephemeral port.
  int io_threads = 2;                          // Threads running the I/O context, >= 1.
  std::size_t body_limit_bytes = 1 << 20;      // Larger request bodies get 413, bytes.
  std::size_t header_limit_bytes = 16 * 1024;  // Larger request headers get 431, bytes.
  // A request's header and body must arrive within this; also the keep-alive idle limit.
  std::chrono::milliseconds read_timeout{30000};
  std::size_t ws_read_message_max_bytes = 64 * 1024;  // Largest WebSocket client message.
  std::chrono::seconds ws_idle_timeout{60};           // A silent WebSocket peer is closed.
  // How long shutdown waits for WebSocket close handshakes before stopping the threads.
  std::chrono::milliseconds shutdown_grace{300};
  std::string stream_path = "/api/v1/stream";  // Where WebSocket upgrades are accepted.
  // Host names besides localhost, loopback and bound addresses that requests may name in
  // Host (DNS rebinding defence, OriginPolicy); e.g. "robot.local". Names only, no port.
  std::vector<std::string> allowed_hosts = {};
  // Origins besides the service's own that may send mutating requests and open WebSockets,
  // as "scheme://host[:port]", e.g. "https://app.foxglove.dev".
  std::vector<std::string> allowed_origins = {};

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_HTTP_SERVER_OPTIONS_H_
