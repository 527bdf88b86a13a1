#include "server/http/http_session.h"

#include <boost/asio/dispatch.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <utility>

#include "server/cli/version.h"
#include "server/http/api_error.h"
#include "server/http/base64.h"
#include "server/http/websocket_session.h"
#include "server/http/websocket_upgrade.h"

namespace vlpg::server::http {

namespace beast = boost::beast;
namespace bhttp = beast::http;
namespace net = boost::asio;

namespace {

constexpr std::size_t kMaxDrainBytes = 16u << 20;  // Unread body discarded before a close.
constexpr std::chrono::seconds kDrainTimeout{2};
constexpr std::size_t kWebSocketNonceBytes = 16;  // RFC 6455 4.1: the key's decoded size.

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string header(const bhttp::request<bhttp::string_body>& req, bhttp::field field) {
  const auto it = req.find(field);
  return it == req.end() ? std::string() : std::string(it->value());
}

// Methods a browser sends cross-site without asking and that change nothing here.
bool is_safe_method(bhttp::verb method) {
  return method == bhttp::verb::get || method == bhttp::verb::head ||
         method == bhttp::verb::options;
}

}  // namespace

HttpSession::HttpSession(net::ip::tcp::socket&& socket,
                         std::shared_ptr<const SessionContext> context)
    : stream_(std::move(socket)), context_(std::move(context)) {}

void HttpSession::run() {
  // Start on the connection's strand (the socket's executor).
  net::dispatch(stream_.get_executor(),
                beast::bind_front_handler(&HttpSession::do_read, shared_from_this()));
}

void HttpSession::do_read() {
  version_ = 11;
  parser_.emplace();
  parser_->body_limit(context_->options.body_limit_bytes);
  parser_->header_limit(static_cast<std::uint32_t>(context_->options.header_limit_bytes));
  stream_.expires_after(context_->options.read_timeout);
  bhttp::async_read_header(
      stream_, buffer_, *parser_,
      beast::bind_front_handler(&HttpSession::on_read_header, shared_from_this()));
}

void HttpSession::on_read_header(beast::error_code ec, std::size_t bytes) {
  if (!ec) version_ = parser_->get().version() == 10 ? 10 : 11;
  if (ec || parser_->is_done()) return on_read(ec, bytes);
  // A client that asked to wait (curl does for bodies over 1 KiB) is told to send the body
  // now; one over the limit has already failed above with body_limit.
  const auto expect = parser_->get().find(bhttp::field::expect);
  if (expect != parser_->get().end() && beast::iequals(expect->value(), "100-continue")) {
    continue_.emplace(bhttp::status::continue_, 11);
    return bhttp::async_write(
        stream_, *continue_,
        beast::bind_front_handler(&HttpSession::on_continue_sent, shared_from_this()));
  }
  on_continue_sent({}, 0);
}

void HttpSession::on_continue_sent(beast::error_code ec, std::size_t) {
  continue_.reset();
  if (ec) return do_close();
  bhttp::async_read(stream_, buffer_, *parser_,
                    beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
}

void HttpSession::on_read(beast::error_code ec, std::size_t) {
  if (ec == bhttp::error::end_of_stream || ec == beast::error::timeout ||
      ec == net::error::operation_aborted || ec == net::error::connection_reset ||
      ec == net::error::eof) {
    return do_close();
  }
  if (ec == bhttp::error::body_limit) {
    return reply_and_close(
        413, "body_too_large",
        "request body exceeds " + std::to_string(context_->options.body_limit_bytes) + " bytes");
  }
  if (ec == bhttp::error::header_limit) {
    return reply_and_close(431, "headers_too_large", "request headers are too large");
  }
  if (ec) return reply_and_close(400, "bad_request", "malformed HTTP request: " + ec.message());
  handle_request();
}

void HttpSession::handle_request() {
  const double started = now_s();
  const bool upgrade = beast::websocket::is_upgrade(parser_->get());
  if (std::optional<HttpResponse> refused = refuse_foreign(upgrade)) {
    return do_write(std::move(*refused), !upgrade && parser_->get().keep_alive(), "refused",
                    started);
  }
  if (upgrade) return handle_upgrade(started);
  bhttp::request<bhttp::string_body> req = parser_->release();
  HttpRequest request;
  request.method = std::string(req.method_string());
  request.target = std::string(req.target());
  split_target(request.target, request.path, request.query);
  request.authorization = header(req, bhttp::field::authorization);
  request.content_type = header(req, bhttp::field::content_type);
  request.body = std::move(req.body());
  Dispatched d = context_->router.dispatch(request);
  do_write(std::move(d.response), req.keep_alive(), d.route, started);
}

std::optional<HttpResponse> HttpSession::refuse_foreign(bool upgrade) const {
  const bhttp::request<bhttp::string_body>& req = parser_->get();
  const std::string host = header(req, bhttp::field::host);
  beast::error_code ec;
  const net::ip::tcp::endpoint local = stream_.socket().local_endpoint(ec);
  const OriginPolicy& policy = context_->origin_policy;
  if (!policy.host_allowed(host, ec ? std::string() : local.address().to_string())) {
    return error_response(403, "forbidden_host",
                          "Host '" + host +
                              "' does not name this service (a DNS rebinding defence); serve it "
                              "with allowed_hosts");
  }
  if ((upgrade || !is_safe_method(req.method())) &&
      !policy.origin_allowed(header(req, bhttp::field::origin), host)) {
    return error_response(403, "forbidden_origin",
                          "a page from Origin '" + header(req, bhttp::field::origin) +
                              "' may not change this service or open its WebSockets; allow it "
                              "with allowed_origins");
  }
  return std::nullopt;
}

void HttpSession::handle_upgrade(double started) {
  std::string path;
  std::map<std::string, std::string> query;
  split_target(std::string(parser_->get().target()), path, query);
  const std::optional<std::string> nonce =
      base64_decode(header(parser_->get(), bhttp::field::sec_websocket_key));
  if (!nonce || nonce->size() != kWebSocketNonceBytes) {
    return reply_and_close(400, "bad_request",
                           "Sec-WebSocket-Key must be the base64 of a 16-byte nonce (RFC 6455)");
  }
  if (path == context_->options.stream_path) {
    stream_.expires_never();  // The WebSocket stream sets its own timeouts.
    WsConnectionOptions ws;
    ws.read_message_max_bytes = context_->options.ws_read_message_max_bytes;
    ws.idle_timeout = context_->options.ws_idle_timeout;
    std::make_shared<WebsocketSession>(stream_.release_socket(), context_->hub, ws)
        ->run(parser_->release());
    return;
  }
  const auto it = context_->upgrades.find(path);
  if (it == context_->upgrades.end()) {
    return reply_and_close(404, "not_found", "no WebSocket endpoint " + path);
  }
  HttpRequest auth;
  auth.authorization = header(parser_->get(), bhttp::field::authorization);
  if (it->second.access == RouteAccess::kMutating && !context_->router.authorized(auth)) {
    HttpResponse denied =
        error_response(401, "unauthorized", "this endpoint needs 'Authorization: Bearer <token>'");
    denied.headers.emplace_back("WWW-Authenticate", "Bearer");
    return do_write(std::move(denied), false, path, started);
  }
  stream_.expires_never();
  it->second.handler(UpgradedConnection{stream_.release_socket(), parser_->release()});
}

void HttpSession::reply_and_close(unsigned status, const std::string& code,
                                  const std::string& message) {
  do_write(error_response(status, code, message), false, "unmatched", now_s());
}

void HttpSession::do_write(HttpResponse response, bool keep_alive, const std::string& route,
                           double started) {
  response_.emplace(static_cast<bhttp::status>(response.status), version_);
  response_->set(bhttp::field::server, std::string("vlpg-nav/") + version());
  response_->set(bhttp::field::content_type, response.content_type);
  for (const auto& [name, value] : response.headers) response_->set(name, value);
  response_->keep_alive(keep_alive);
  response_->body() = std::move(response.body);
  response_->prepare_payload();
  const std::string method = parser_ && parser_->is_header_done()
                                 ? std::string(parser_->get().method_string())
                                 : std::string("-");
  context_->metrics
      .counter("vlpg_http_requests_total", "HTTP requests by route, method and status.",
               {{"route", route}, {"method", method}, {"status", std::to_string(response.status)}})
      .increment();
  context_->metrics
      .histogram("vlpg_http_request_duration_seconds",
                 "Time from a parsed request to its queued response, by route.",
                 MetricsRegistry::default_latency_buckets(), {{"route", route}})
      .observe(now_s() - started);
  if (response.status >= 500) {
    context_->log.error("request failed", {{"route", route}, {"status", response.status}});
  }
  stream_.expires_after(context_->options.read_timeout);
  bhttp::async_write(
      stream_, *response_,
      beast::bind_front_handler(&HttpSession::on_write, shared_from_this(), keep_alive));
}

void HttpSession::on_write(bool keep_alive, beast::error_code ec, std::size_t) {
  response_.reset();
  if (ec) return do_close();
  if (!keep_alive) return do_drain();
  do_read();
}

// A lingering close: stop sending, then read and discard what the client still sends (e.g.
// the rest of an oversized body) so that closing does not reset the connection before the
// client has read the response.
void HttpSession::do_drain() {
  beast::error_code ignored;
  stream_.socket().shutdown(net::ip::tcp::socket::shutdown_send, ignored);
  stream_.expires_after(kDrainTimeout);
  stream_.async_read_some(net::buffer(drain_buffer_),
                          beast::bind_front_handler(&HttpSession::on_drain, shared_from_this()));
}

void HttpSession::on_drain(beast::error_code ec, std::size_t bytes) {
  drained_ += bytes;
  if (ec || drained_ > kMaxDrainBytes) return do_close();
  stream_.async_read_some(net::buffer(drain_buffer_),
                          beast::bind_front_handler(&HttpSession::on_drain, shared_from_this()));
}

void HttpSession::do_close() {
  beast::error_code ignored;
  stream_.socket().shutdown(net::ip::tcp::socket::shutdown_both, ignored);
  stream_.socket().close(ignored);
}

}  // namespace vlpg::server::http
