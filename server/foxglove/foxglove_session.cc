#include "server/foxglove/foxglove_session.h"

#include <boost/asio/buffer.hpp>
#include <boost/asio/post.hpp>
#include <string_view>
#include <utility>
#include <vector>

#include "server/cli/version.h"
#include "server/http/stream_hub.h"

namespace vlpg::server::foxglove {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;

namespace {

// True when the comma-separated Sec-WebSocket-Protocol list 'offered' holds kSubprotocol.
bool offers_subprotocol(std::string_view offered) {
  while (!offered.empty()) {
    const std::size_t comma = offered.find(',');
    std::string_view item = offered.substr(0, comma);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (item == kSubprotocol) return true;
    if (comma == std::string_view::npos) break;
    offered.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace

FoxgloveSession::FoxgloveSession(net::ip::tcp::socket&& socket,
                                 std::shared_ptr<FoxgloveBridge> bridge,
                                 FoxgloveSessionOptions options)
    : ws_(std::move(socket)), bridge_(std::move(bridge)), options_(options) {}

FoxgloveSession::~FoxgloveSession() { bridge_->leave(this); }

void FoxgloveSession::run(beast::http::request<beast::http::string_body> request) {
  const beast::string_view offered = request[beast::http::field::sec_websocket_protocol];
  if (!offers_subprotocol(std::string_view(offered.data(), offered.size()))) {
    return reject(std::string("this endpoint speaks the Foxglove WebSocket protocol: offer the ") +
                  kSubprotocol + " subprotocol");
  }
  websocket::stream_base::timeout timeout =
      websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeout.idle_timeout = options_.idle_timeout;
  ws_.set_option(timeout);
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
    res.set(beast::http::field::server, std::string("vlpg-nav/") + version());
    res.set(beast::http::field::sec_websocket_protocol, kSubprotocol);
  }));
  ws_.read_message_max(options_.read_message_max_bytes);
  ws_.async_accept(request,
                   beast::bind_front_handler(&FoxgloveSession::on_accept, shared_from_this()));
}

void FoxgloveSession::reject(std::string reason) {
  rejection_.result(beast::http::status::bad_request);
  rejection_.set(beast::http::field::content_type, "text/plain");
  rejection_.keep_alive(false);
  rejection_.body() = std::move(reason) + "\n";
  rejection_.prepare_payload();
  ws_.next_layer().expires_after(std::chrono::seconds(10));
  beast::http::async_write(
      ws_.next_layer(), rejection_, [self = shared_from_this()](beast::error_code, std::size_t) {
        beast::error_code ignored;
        self->ws_.next_layer().socket().shutdown(net::ip::tcp::socket::shutdown_both, ignored);
      });
}

void FoxgloveSession::on_accept(beast::error_code ec) {
  if (ec) return;  // The handshake failed; the session ends with this handler.
  open_ = true;
  bridge_->join(shared_from_this());
  enqueue_control(server_info("vlpg-nav " + std::string(version()), {}, {}, bridge_->session_id()));
  enqueue_control(advertise(advertised_channels()));
  do_read();
}

void FoxgloveSession::do_read() {
  ws_.async_read(buffer_, beast::bind_front_handler(&FoxgloveSession::on_read, shared_from_this()));
}

void FoxgloveSession::on_read(beast::error_code ec, std::size_t) {
  if (ec) {
    // Closed by the peer, timed out, or a message over read_message_max (Beast then fails the
    // connection with 1009): nothing more to read; pending writes fail on their own.
    open_ = false;
    return;
  }
  const std::string data = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  if (ws_.got_text()) {
    handle_text(data);
  } else {
    const auto binary = parse_client_binary(data);
    status_error(std::holds_alternative<ProtocolError>(binary)
                     ? std::get<ProtocolError>(binary).message
                     : "client message data needs the clientPublish capability, which this "
                       "server does not offer");
  }
  do_read();
}

void FoxgloveSession::handle_text(const std::string& text) {
  const ClientMessage message = parse_client_message(text);
  if (const auto* error = std::get_if<ProtocolError>(&message)) return status_error(error->message);
  if (const auto* s = std::get_if<Subscribe>(&message)) return handle_subscribe(*s);
  if (const auto* u = std::get_if<Unsubscribe>(&message)) return handle_unsubscribe(*u);
  status_error(
      "advertise/unadvertise need the clientPublish capability, which this server "
      "does not offer");
}

void FoxgloveSession::handle_subscribe(const Subscribe& subscribe) {
  for (const Subscription& s : subscribe.subscriptions) {
    const std::optional<Channel> channel = channel_from_id(s.channel_id);
    if (!channel) {
      status_error("subscribe: no channel " + std::to_string(s.channel_id));
      continue;
    }
    if (subscriptions_.count(s.id) != 0) {
      status_error("subscribe: subscription id " + std::to_string(s.id) + " is in use");
      continue;
    }
    auto& owner = subscription_of_[static_cast<std::size_t>(*channel)];
    if (owner) {
      status_error("subscribe: channel " + std::to_string(s.channel_id) +
                   " already has subscription " + std::to_string(*owner));
      continue;
    }
    owner = s.id;
    subscriptions_.emplace(s.id, *channel);
    channels_.fetch_or(1u << static_cast<unsigned>(*channel));
    if (is_latest_only(*channel)) {
      if (std::optional<ChannelMessage> latest = bridge_->latest(*channel)) {
        enqueue_message(std::move(*latest));
      }
    }
  }
}

void FoxgloveSession::handle_unsubscribe(const Unsubscribe& unsubscribe) {
  for (const std::uint32_t id : unsubscribe.subscription_ids) {
    const auto it = subscriptions_.find(id);
    if (it == subscriptions_.end()) {
      status_error("unsubscribe: no subscription " + std::to_string(id));
      continue;
    }
    const auto index = static_cast<std::size_t>(it->second);
    channels_.fetch_and(~(1u << static_cast<unsigned>(index)));
    subscription_of_[index].reset();
    latest_[index].reset();  // Queued messages of the channel are skipped at write time.
    subscriptions_.erase(it);
  }
}

void FoxgloveSession::send(const ChannelMessage& message) {
  net::post(ws_.get_executor(),
            beast::bind_front_handler(&FoxgloveSession::on_send, shared_from_this(), message));
}

void FoxgloveSession::close_going_away() {
  net::post(ws_.get_executor(), [self = shared_from_this()] {
    self->do_close(static_cast<std::uint16_t>(websocket::close_code::going_away),
                   "service shutting down");
  });
}

void FoxgloveSession::on_send(ChannelMessage message) {
  if (!open_ || !subscription_of_[static_cast<std::size_t>(message.channel)]) return;
  enqueue_message(std::move(message));
}

void FoxgloveSession::enqueue_message(ChannelMessage message) {
  const Channel channel = message.channel;
  if (is_latest_only(channel)) {
    auto& slot = latest_[static_cast<std::size_t>(channel)];
    if (!slot) queue_.push_back({Pending::Kind::kLatestMarker, channel, nullptr, {}});
    slot = std::move(message);  // An unsent older message of the channel is replaced.
  } else {
    if (queued_ >= bridge_->options().event_queue_limit) {
      do_close(http::kCloseTooFarBehind, "too far behind; resync from REST by seq");
      return;
    }
    queue_.push_back({Pending::Kind::kMessage, channel, nullptr, std::move(message)});
    ++queued_;
  }
  if (!writing_) do_write();
}

void FoxgloveSession::enqueue_control(std::string text) {
  if (!open_) return;
  if (queued_ >= bridge_->options().event_queue_limit) {
    do_close(static_cast<std::uint16_t>(websocket::close_code::policy_error),
             "too many unread replies");
    return;
  }
  queue_.push_back({Pending::Kind::kControl,
                    Channel::kEvents,
                    std::make_shared<const std::string>(std::move(text)),
                    {}});
  ++queued_;
  if (!writing_) do_write();
}

void FoxgloveSession::status_error(const std::string& message) {
  enqueue_control(status(StatusLevel::kError, message));
}

void FoxgloveSession::do_write() {
  while (!queue_.empty()) {
    Pending next = std::move(queue_.front());
    queue_.pop_front();
    if (next.kind == Pending::Kind::kControl) {
      --queued_;
      in_flight_ = std::move(next.text);
      writing_ = true;
      ws_.text(true);
      ws_.async_write(net::buffer(*in_flight_),
                      beast::bind_front_handler(&FoxgloveSession::on_write, shared_from_this()));
      return;
    }
    ChannelMessage message;
    if (next.kind == Pending::Kind::kMessage) {
      --queued_;
      message = std::move(next.message);
    } else {
      auto& slot = latest_[static_cast<std::size_t>(next.channel)];
      if (!slot) continue;  // Unsubscribed since it was queued.
      message = std::move(*slot);
      slot.reset();
    }
    const auto& subscription = subscription_of_[static_cast<std::size_t>(message.channel)];
    if (!subscription || !message.payload) continue;
    header_ = message_data_header(*subscription, message.timestamp_ns);
    in_flight_ = std::move(message.payload);
    writing_ = true;
    ws_.binary(true);
    const std::array<net::const_buffer, 2> frame{net::buffer(header_), net::buffer(*in_flight_)};
    ws_.async_write(frame,
                    beast::bind_front_handler(&FoxgloveSession::on_write, shared_from_this()));
    return;
  }
}

void FoxgloveSession::on_write(beast::error_code ec, std::size_t) {
  writing_ = false;
  in_flight_.reset();
  if (ec) {
    open_ = false;
    drop_pending();
    return;
  }
  if (close_after_write_) {
    close_after_write_ = false;
    ws_.async_close(
        websocket::close_reason(static_cast<websocket::close_code>(close_code_), close_reason_),
        [self = shared_from_this()](beast::error_code) {});
    return;
  }
  if (open_) do_write();
}

void FoxgloveSession::do_close(std::uint16_t code, std::string reason) {
  if (!open_) return;
  open_ = false;
  drop_pending();  // What is queued will never be sent: free it now.
  if (writing_) {
    close_after_write_ = true;
    close_code_ = code;
    close_reason_ = std::move(reason);
    return;
  }
  ws_.async_close(websocket::close_reason(static_cast<websocket::close_code>(code), reason),
                  [self = shared_from_this()](beast::error_code) {});
}

void FoxgloveSession::drop_pending() {
  queue_.clear();
  latest_ = {};
  queued_ = 0;
}

}  // namespace vlpg::server::foxglove
