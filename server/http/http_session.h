#ifndef VLPG_SERVER_HTTP_HTTP_SESSION_H_
#define VLPG_SERVER_HTTP_HTTP_SESSION_H_

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "server/http/http_server.h"
#include "server/http/http_server_options.h"
#include "server/http/json_log.h"
#include "server/http/metrics_registry.h"
#include "server/http/origin_policy.h"
#include "server/http/router.h"
#include "server/http/stream_hub.h"

namespace vlpg::server::http {

// An extra WebSocket endpoint (HttpServer::add_websocket_endpoint).
struct UpgradeEndpoint {
  RouteAccess access;
  UpgradeHandler handler;
};

// What every session shares (owned by HttpServer, outlives the sessions' handlers).
struct SessionContext {
  const HttpServerOptions& options;
  const Router& router;
  MetricsRegistry& metrics;
  std::shared_ptr<StreamHub> hub;
  JsonLog& log;
  std::map<std::string, UpgradeEndpoint> upgrades;  // By path.
  OriginPolicy origin_policy;                       // From options' bind and allowed_*.
};

// One HTTP/1.1 connection (Beast chat-multi's http_session): reads a request with bounded
// header, body and time, dispatches it through the router, writes the response and reads the
// next while the connection is kept alive; hands WebSocket upgrades of the stream path to a
// WebsocketSession. One request (and so one write) at a time; runs on its strand.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(boost::asio::ip::tcp::socket&& socket, std::shared_ptr<const SessionContext> context);

  void run();

 private:
  using Parser = boost::beast::http::request_parser<boost::beast::http::string_body>;
  using Response = boost::beast::http::response<boost::beast::http::string_body>;

  void do_read();
  void on_read_header(boost::beast::error_code ec, std::size_t bytes);
  void on_continue_sent(boost::beast::error_code ec, std::size_t bytes);
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void handle_request();
  void handle_upgrade(double started);
  // The refusal of the request just read when its Host or (for an upgrade or an unsafe
  // method) its Origin is not this service's; nullopt when it may go on.
  std::optional<HttpResponse> refuse_foreign(bool upgrade) const;
  void reply_and_close(unsigned status, const std::string& code, const std::string& message);
  void do_write(HttpResponse response, bool keep_alive, const std::string& route, double started);
  void on_write(bool keep_alive, boost::beast::error_code ec, std::size_t bytes);
  void do_drain();
  void on_drain(boost::beast::error_code ec, std::size_t bytes);
  void do_close();

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  std::shared_ptr<const SessionContext> context_;
  std::optional<Parser> parser_;
  std::optional<Response> response_;  // The response in flight.
  std::optional<boost::beast::http::response<boost::beast::http::empty_body>> continue_;
  std::array<char, 4096> drain_buffer_{};
  std::size_t drained_ = 0;
  unsigned version_ = 11;  // The request's HTTP version (10 or 11): the response's too.
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_HTTP_SESSION_H_
