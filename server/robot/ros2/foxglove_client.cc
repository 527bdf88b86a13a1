#include "server/robot/ros2/foxglove_client.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/post.hpp>
#include <optional>
#include <utility>

namespace vlpg::server::robot::ros2 {

namespace net = boost::asio;
namespace beast = boost::beast;
using tcp = net::ip::tcp;

inline constexpr const char* kFoxgloveSubprotocol = "foxglove.websocket.v1";
inline constexpr const char* kDefaultBridgePort = "8765";

BridgeUrl parse_bridge_url(const std::string& url) {
  const std::string scheme = "ws://";
  if (url.rfind(scheme, 0) != 0) {
    throw BridgeUrlError("ros2_bridge '" + url + "' must start with ws:// (wss is not supported)");
  }
  BridgeUrl out;
  std::string rest = url.substr(scheme.size());
  if (const std::size_t slash = rest.find('/'); slash != std::string::npos) {
    out.target = rest.substr(slash);
    rest = rest.substr(0, slash);
  }
  const std::size_t colon = rest.rfind(':');
  const bool bracketed = !rest.empty() && rest.front() == '[';
  if (colon != std::string::npos && (!bracketed || rest[colon - 1] == ']')) {
    out.port = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
  } else {
    out.port = kDefaultBridgePort;
  }
  if (bracketed && rest.size() > 2 && rest.back() == ']') rest = rest.substr(1, rest.size() - 2);
  out.host = rest;
  const bool digits = !out.port.empty() && out.port.size() <= 5 &&
                      out.port.find_first_not_of("0123456789") == std::string::npos;
  if (out.host.empty() || !digits || std::stoi(out.port) > 65535) {
    throw BridgeUrlError("ros2_bridge '" + url + "' is not ws://host[:port][/path]");
  }
  return out;
}

http::WsConnectionOptions FoxgloveClientOptions::default_connection() {
  http::WsConnectionOptions o;
  o.read_message_max_bytes = 16 << 20;
  o.idle_timeout = std::chrono::seconds(10);
  o.send_queue_limit = 64;  // Commands only: a bridge that reads none of 64 is stuck.
  return o;
}

void FoxgloveClientOptions::validate() const {
  parse_bridge_url(url);
  if (reconnect_min.count() <= 0) {
    throw std::invalid_argument("FoxgloveClientOptions.reconnect_min must be > 0");
  }
  if (reconnect_max < reconnect_min) {
    throw std::invalid_argument("FoxgloveClientOptions.reconnect_max must be >= reconnect_min");
  }
  if (connect_timeout.count() <= 0) {
    throw std::invalid_argument("FoxgloveClientOptions.connect_timeout must be > 0");
  }
  connection.validate();
}

// One connection attempt: its socket until the WebSocket takes it, then the WsConnection.
// Pending operations hold it; the client holds the current one.
class FoxgloveClient::Connection : public http::WsHandler,
                                   public std::enable_shared_from_this<Connection> {
 public:
  Connection(FoxgloveClient& client, net::io_context& io)
      : client_(client), socket_(io), timer_(io) {}

  FoxgloveClient& client_;
  tcp::socket socket_;
  std::optional<http::WsConnection> ws_;
  net::steady_timer timer_;  // The connect + handshake deadline.
  bool ended_ = false;

  void on_open() override {
    timer_.cancel();
    client_.on_open(this);
  }
  void on_text(std::string text) override { client_.on_text(this, text); }
  void on_binary(std::string data) override { client_.on_binary(this, data); }
  void on_closed() override { end("connection closed"); }
  void end(const std::string& why) {
    if (ended_) return;
    ended_ = true;
    timer_.cancel();
    client_.on_closed(this, why);
  }
};

FoxgloveClient::FoxgloveClient(net::io_context& io, FoxgloveClientOptions options,
                               FoxgloveClientListener& listener, http::JsonLog& log)
    : io_(io),
      options_(std::move(options)),
      url_(parse_bridge_url(options_.url)),
      listener_(listener),
      log_(log),
      resolver_(io),
      retry_timer_(io),
      backoff_(options_.reconnect_min) {
  options_.validate();
}

FoxgloveClient::~FoxgloveClient() = default;

void FoxgloveClient::start() {
  net::post(io_, [this] { do_connect(); });
}

void FoxgloveClient::stop() {
  net::post(io_, [this] {
    stopping_ = true;
    retry_timer_.cancel();
    resolver_.cancel();
    if (!connection_) return;
    connection_->timer_.cancel();
    if (connection_->ws_ && connection_->ws_->open()) {
      connection_->ws_->close(1001, "service shutting down");
    } else {
      beast::error_code ignored;
      connection_->socket_.close(ignored);
    }
  });
}

bool FoxgloveClient::connected() const {
  return connection_ && greeted_ && connection_->ws_ && connection_->ws_->open();
}

bool FoxgloveClient::send_text(std::string text) {
  if (!connected()) return false;
  return connection_->ws_->send(
      http::text_frame(std::make_shared<const std::string>(std::move(text))));
}

bool FoxgloveClient::send_binary(std::string frame, int latest_slot) {
  if (!connected()) return false;
  http::WsFrame f;
  f.head = std::move(frame);
  f.binary = true;
  if (latest_slot >= 0) {
    connection_->ws_->send_latest(static_cast<std::size_t>(latest_slot), std::move(f));
    return true;
  }
  return connection_->ws_->send(std::move(f));
}

void FoxgloveClient::do_connect() {
  if (stopping_) return;
  auto c = std::make_shared<Connection>(*this, io_);
  connection_ = c;
  greeted_ = false;
  c->timer_.expires_after(options_.connect_timeout);
  c->timer_.async_wait([c](beast::error_code ec) {
    if (ec) return;
    // The pending connect fails with it; the handshake after it has Beast's own timeout.
    beast::error_code ignored;
    if (!c->ws_) c->socket_.close(ignored);
  });
  resolver_.async_resolve(
      url_.host, url_.port, [this, c](beast::error_code ec, tcp::resolver::results_type results) {
        if (ec) return c->end("cannot resolve " + url_.host + ": " + ec.message());
        net::async_connect(
            c->socket_, results,
            [this, c](beast::error_code e, const tcp::endpoint&) { on_connect(c, e); });
      });
}

void FoxgloveClient::on_connect(const std::shared_ptr<Connection>& c, beast::error_code ec) {
  if (ec) return c->end("cannot connect: " + ec.message());
  if (c != connection_ || stopping_) return c->end("superseded");
  c->timer_.cancel();
  c->ws_.emplace(std::move(c->socket_), options_.connection, 2, *c);
  c->ws_->handshake(c, url_.host + ":" + url_.port, url_.target,
                    [](beast::websocket::request_type& req) {
                      req.set(beast::http::field::sec_websocket_protocol, kFoxgloveSubprotocol);
                    });
}

void FoxgloveClient::on_open(Connection* c) {
  if (c != connection_.get()) return;
  const auto& response = c->ws_->response();
  const auto protocol = response[beast::http::field::sec_websocket_protocol];
  if (protocol != kFoxgloveSubprotocol) {
    log_.warn("the bridge did not select the Foxglove subprotocol",
              {{"url", options_.url}, {"selected", std::string(protocol)}});
  }
}

void FoxgloveClient::on_text(Connection* c, const std::string& text) {
  if (c != connection_.get()) return;
  ServerMessage message = parse_server_message(text);
  if (auto* info = std::get_if<ServerInfo>(&message)) {
    greeted_ = true;
    backoff_ = options_.reconnect_min;
    ++connections_;
    listener_.on_connected(*info);
  } else if (!greeted_) {
    return;  // The protocol starts with serverInfo; nothing else means anything before it.
  } else if (const auto* a = std::get_if<Advertise>(&message)) {
    listener_.on_advertise(*a);
  } else if (const auto* u = std::get_if<Unadvertise>(&message)) {
    listener_.on_unadvertise(*u);
  } else if (const auto* s = std::get_if<ServerStatus>(&message)) {
    listener_.on_status(*s);
  } else if (const auto* e = std::get_if<ServerProtocolError>(&message)) {
    log_.warn("ignored a bridge message", {{"error", e->message}});
  }
}

void FoxgloveClient::on_binary(Connection* c, const std::string& data) {
  if (c != connection_.get() || !greeted_) return;
  MessageData message;
  if (parse_message_data(data, message)) listener_.on_message(message);
}

void FoxgloveClient::on_closed(Connection* c, const std::string& why) {
  if (c != connection_.get()) return;
  const bool was_greeted = greeted_;
  greeted_ = false;
  connection_.reset();
  if (was_greeted) listener_.on_disconnected(why);
  if (stopping_) return;
  if (!was_greeted) {
    log_.warn("cannot reach the ROS 2 bridge; retrying",
              {{"url", options_.url}, {"why", why}, {"retry_ms", backoff_.count()}});
  }
  schedule_reconnect();
}

void FoxgloveClient::schedule_reconnect() {
  retry_timer_.expires_after(backoff_);
  backoff_ = std::min(backoff_ * 2, options_.reconnect_max);
  retry_timer_.async_wait([this](beast::error_code ec) {
    if (!ec) do_connect();
  });
}

}  // namespace vlpg::server::robot::ros2
