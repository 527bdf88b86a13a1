#include "server/http/websocket_session.h"

#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

namespace vlpg::server::http {

namespace websocket = boost::beast::websocket;
namespace net = boost::asio;

namespace {

std::string control_error(const std::string& code, const std::string& message) {
  return nlohmann::json{{"type", "error"}, {"error", {{"code", code}, {"message", message}}}}
      .dump();
}

WsConnectionOptions with_queue_limit(WsConnectionOptions options, std::size_t limit) {
  options.send_queue_limit = limit;
  return options;
}

}  // namespace

WebsocketSession::WebsocketSession(net::ip::tcp::socket&& socket, std::shared_ptr<StreamHub> hub,
                                   WsConnectionOptions options)
    : hub_(std::move(hub)),
      connection_(std::move(socket), with_queue_limit(options, hub_->options().event_queue_limit),
                  kStreamTopicCount, *this) {}

WebsocketSession::~WebsocketSession() { hub_->leave(this); }

void WebsocketSession::run(boost::beast::http::request<boost::beast::http::string_body> request) {
  connection_.accept(shared_from_this(), std::move(request));
}

void WebsocketSession::on_open() { hub_->join(shared_from_this()); }

void WebsocketSession::on_closed() { hub_->leave(this); }

void WebsocketSession::on_binary(std::string data) {
  on_text(std::move(data));  // The stream never told clients apart by opcode.
}

void WebsocketSession::on_text(std::string text) {
  const nlohmann::json message = nlohmann::json::parse(text, nullptr, false);
  if (message.is_discarded() || !message.is_object()) {
    return reply(control_error("malformed_json", "expected a JSON object"));
  }
  const auto it = message.find("subscribe");
  if (it == message.end() || !it->is_array() || message.size() != 1) {
    return reply(
        control_error("invalid_message", "expected {\"subscribe\": [topic, ...]} and no more"));
  }
  std::uint32_t topics = 0;
  nlohmann::json names = nlohmann::json::array();
  for (const nlohmann::json& name : *it) {
    const auto topic = name.is_string() ? parse_stream_topic(name.get<std::string>())
                                        : std::optional<StreamTopic>{};
    if (!topic) {
      return reply(control_error("unknown_topic", "unknown topic " + name.dump() +
                                                      "; known: pose, map, frame, events, graph"));
    }
    topics |= 1u << static_cast<unsigned>(*topic);
  }
  for (std::size_t i = 0; i < kStreamTopicCount; ++i) {
    if (topics & (1u << i)) names.push_back(to_string(static_cast<StreamTopic>(i)));
  }
  topics_.store(topics);
  reply(nlohmann::json{{"type", "subscribed"}, {"topics", names}}.dump());
}

void WebsocketSession::send(StreamTopic topic, std::shared_ptr<const std::string> message) {
  net::post(connection_.get_executor(),
            [self = shared_from_this(), topic, message = std::move(message)]() mutable {
              self->on_send(topic, std::move(message));
            });
}

void WebsocketSession::close_going_away() {
  net::post(connection_.get_executor(), [self = shared_from_this()] {
    self->connection_.close(static_cast<std::uint16_t>(websocket::close_code::going_away),
                            "service shutting down");
  });
}

void WebsocketSession::on_send(StreamTopic topic, std::shared_ptr<const std::string> message) {
  WsFrame frame = text_frame(std::move(message));
  if (is_latest_only(topic)) {
    // The unsent older message of this topic is replaced.
    if (connection_.send_latest(static_cast<std::size_t>(topic), std::move(frame))) {
      hub_->count_dropped(topic);
    }
  } else if (!connection_.send(std::move(frame))) {
    hub_->count_closed_too_far_behind();
    connection_.close(kCloseTooFarBehind, "too far behind; resync from REST by seq");
  }
}

void WebsocketSession::reply(std::string message) {
  if (!connection_.send(text_frame(std::move(message)))) {
    connection_.close(static_cast<std::uint16_t>(websocket::close_code::policy_error),
                      "too many unread replies");
  }
}

}  // namespace vlpg::server::http
