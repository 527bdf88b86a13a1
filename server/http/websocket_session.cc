#include "server/http/websocket_session.h"

#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "server/cli/version.h"

namespace vlpg::server::http {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;

namespace {

std::string control_error(const std::string& code, const std::string& message) {
  return nlohmann::json{{"type", "error"}, {"error", {{"code", code}, {"message", message}}}}
      .dump();
}

}  // namespace

WebsocketSession::WebsocketSession(net::ip::tcp::socket&& socket, std::shared_ptr<StreamHub> hub,
                                   WebsocketSessionOptions options)
    : ws_(std::move(socket)), hub_(std::move(hub)), options_(options) {}

WebsocketSession::~WebsocketSession() { hub_->leave(this); }

void WebsocketSession::run(beast::http::request<beast::http::string_body> request) {
  websocket::stream_base::timeout timeout =
      websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeout.idle_timeout = options_.idle_timeout;
  ws_.set_option(timeout);
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
    res.set(beast::http::field::server, std::string("vlpg-nav/") + version());
  }));
  ws_.read_message_max(options_.read_message_max_bytes);
  ws_.async_accept(request,
                   beast::bind_front_handler(&WebsocketSession::on_accept, shared_from_this()));
}

void WebsocketSession::on_accept(beast::error_code ec) {
  if (ec) return;  // The handshake failed; the session ends with this handler.
  open_ = true;
  hub_->join(shared_from_this());
  do_read();
}

void WebsocketSession::do_read() {
  ws_.async_read(buffer_,
                 beast::bind_front_handler(&WebsocketSession::on_read, shared_from_this()));
}

void WebsocketSession::on_read(beast::error_code ec, std::size_t) {
  if (ec) {
    // Closed by the peer, timed out, or a message over read_message_max (Beast then fails
    // the connection with 1009): nothing more to read; pending writes fail on their own.
    open_ = false;
    return;
  }
  const std::string text = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  handle_client_message(text);
  do_read();
}

void WebsocketSession::handle_client_message(const std::string& text) {
  const nlohmann::json message = nlohmann::json::parse(text, nullptr, false);
  if (message.is_discarded() || !message.is_object()) {
    enqueue_control(control_error("malformed_json", "expected a JSON object"));
    return;
  }
  const auto it = message.find("subscribe");
  if (it == message.end() || !it->is_array() || message.size() != 1) {
    enqueue_control(
        control_error("invalid_message", "expected {\"subscribe\": [topic, ...]} and no more"));
    return;
  }
  std::uint32_t topics = 0;
  nlohmann::json names = nlohmann::json::array();
  for (const nlohmann::json& name : *it) {
    const auto topic = name.is_string() ? parse_stream_topic(name.get<std::string>())
                                        : std::optional<StreamTopic>{};
    if (!topic) {
      enqueue_control(control_error(
          "unknown_topic",
          "unknown topic " + name.dump() + "; known: pose, map, frame, events, graph"));
      return;
    }
    topics |= 1u << static_cast<unsigned>(*topic);
  }
  for (std::size_t i = 0; i < kStreamTopicCount; ++i) {
    if (topics & (1u << i)) names.push_back(to_string(static_cast<StreamTopic>(i)));
  }
  topics_.store(topics);
  enqueue_control(nlohmann::json{{"type", "subscribed"}, {"topics", names}}.dump());
}

void WebsocketSession::send(StreamTopic topic, std::shared_ptr<const std::string> message) {
  net::post(ws_.get_executor(),
            beast::bind_front_handler(&WebsocketSession::on_send, shared_from_this(), topic,
                                      std::move(message)));
}

void WebsocketSession::close_going_away() {
  net::post(ws_.get_executor(), [self = shared_from_this()] {
    self->do_close(static_cast<std::uint16_t>(websocket::close_code::going_away),
                   "service shutting down");
  });
}

void WebsocketSession::on_send(StreamTopic topic, std::shared_ptr<const std::string> message) {
  if (!open_) return;
  if (is_latest_only(topic)) {
    auto& slot = latest_[static_cast<std::size_t>(topic)];
    if (slot) {
      hub_->count_dropped(topic);  // The unsent older message of this topic is replaced.
    } else {
      queue_.push_back({true, topic, nullptr});
    }
    slot = std::move(message);
  } else {
    if (queued_sequenced_ >= hub_->options().event_queue_limit) {
      hub_->count_closed_too_far_behind();
      do_close(kCloseTooFarBehind, "too far behind; resync from REST by seq");
      return;
    }
    queue_.push_back({false, topic, std::move(message)});
    ++queued_sequenced_;
  }
  if (!writing_) do_write();
}

void WebsocketSession::enqueue_control(std::string message) {
  if (!open_) return;
  if (queued_sequenced_ >= hub_->options().event_queue_limit) {
    do_close(static_cast<std::uint16_t>(websocket::close_code::policy_error),
             "too many unread replies");
    return;
  }
  queue_.push_back({false, StreamTopic::kEvents, std::make_shared<const std::string>(message)});
  ++queued_sequenced_;
  if (!writing_) do_write();
}

void WebsocketSession::do_write() {
  if (queue_.empty()) return;
  Pending next = std::move(queue_.front());
  queue_.pop_front();
  if (next.latest_marker) {
    in_flight_ = std::move(latest_[static_cast<std::size_t>(next.topic)]);
  } else {
    in_flight_ = std::move(next.message);
    --queued_sequenced_;
  }
  writing_ = true;
  ws_.text(true);
  ws_.async_write(net::buffer(*in_flight_),
                  beast::bind_front_handler(&WebsocketSession::on_write, shared_from_this()));
}

void WebsocketSession::on_write(beast::error_code ec, std::size_t) {
  writing_ = false;
  in_flight_.reset();
  if (ec) {
    open_ = false;
    queue_.clear();
    latest_ = {};
    queued_sequenced_ = 0;
    return;
  }
  if (close_after_write_) {
    close_after_write_ = false;
    ws_.async_close(
        websocket::close_reason(static_cast<websocket::close_code>(close_code_), close_reason_),
        beast::bind_front_handler(&WebsocketSession::on_close, shared_from_this()));
    return;
  }
  if (open_) do_write();
}

void WebsocketSession::do_close(std::uint16_t code, std::string reason) {
  if (!open_) return;
  open_ = false;
  // What is queued will never be sent: free it now, so a stalled client holds no more.
  queue_.clear();
  latest_ = {};
  queued_sequenced_ = 0;
  if (writing_) {
    close_after_write_ = true;
    close_code_ = code;
    close_reason_ = std::move(reason);
    return;
  }
  ws_.async_close(websocket::close_reason(static_cast<websocket::close_code>(code), reason),
                  beast::bind_front_handler(&WebsocketSession::on_close, shared_from_this()));
}

void WebsocketSession::on_close(beast::error_code) {
  // Closed (or the close failed because the peer vanished); the session ends with the last
  // handler that holds it.
}

}  // namespace vlpg::server::http
