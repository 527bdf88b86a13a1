#include "server/foxglove/foxglove_session.h"

#include <boost/asio/post.hpp>
#include <string_view>
#include <utility>
#include <vector>

#include "server/cli/version.h"
#include "server/http/stream_hub.h"

namespace vlpg::server::foxglove {

namespace bhttp = boost::beast::http;
namespace websocket = boost::beast::websocket;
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

// The entries of one subscribe or unsubscribe that were refused, answered as one status: a
// client that reads promptly must not be closed for "too many unread replies" because one
// message named a thousand unknown channels.
class Refusals {
 public:
  static constexpr std::size_t kListed = 8;  // Reasons spelled out; the rest are counted.

  void add(std::string reason) {
    if (reasons_.size() < kListed) reasons_.push_back(std::move(reason));
    ++count_;
  }
  bool empty() const { return count_ == 0; }
  // "subscribe: no channel 99" or "subscribe: 3 of 5 entries refused: no channel 98; ...".
  std::string message(const std::string& op, std::size_t entries) const {
    std::string text = op + ": ";
    if (count_ > 1) {
      text += std::to_string(count_) + " of " + std::to_string(entries) + " entries refused: ";
    }
    for (std::size_t i = 0; i < reasons_.size(); ++i) text += (i ? "; " : "") + reasons_[i];
    if (count_ > reasons_.size()) {
      text += "; and " + std::to_string(count_ - reasons_.size()) + " more";
    }
    return text;
  }

 private:
  std::vector<std::string> reasons_;
  std::size_t count_ = 0;
};

http::WsConnectionOptions with_queue_limit(http::WsConnectionOptions options, std::size_t limit) {
  options.send_queue_limit = limit;
  return options;
}

}  // namespace

FoxgloveSession::FoxgloveSession(net::ip::tcp::socket&& socket,
                                 std::shared_ptr<FoxgloveBridge> bridge,
                                 http::WsConnectionOptions options)
    : bridge_(std::move(bridge)),
      connection_(std::move(socket),
                  with_queue_limit(options, bridge_->options().event_queue_limit), kChannelCount,
                  *this) {}

FoxgloveSession::~FoxgloveSession() { bridge_->leave(this); }

void FoxgloveSession::run(bhttp::request<bhttp::string_body> request) {
  const boost::beast::string_view offered = request[bhttp::field::sec_websocket_protocol];
  if (!offers_subprotocol(std::string_view(offered.data(), offered.size()))) {
    http::WsConnection::Response rejection;
    rejection.result(bhttp::status::bad_request);
    rejection.set(bhttp::field::content_type, "text/plain");
    rejection.body() =
        std::string("this endpoint speaks the Foxglove WebSocket protocol: offer the ") +
        kSubprotocol + " subprotocol\n";
    return connection_.reject(shared_from_this(), std::move(rejection));
  }
  connection_.accept(shared_from_this(), std::move(request), kSubprotocol);
}

void FoxgloveSession::on_open() {
  bridge_->join(shared_from_this());
  reply(server_info("vlpg-nav " + std::string(version()), {}, {}, bridge_->session_id()));
  reply(advertise(advertised_channels()));
}

void FoxgloveSession::on_closed() { bridge_->leave(this); }

void FoxgloveSession::on_binary(std::string data) {
  const auto binary = parse_client_binary(data);
  status_error(std::holds_alternative<ProtocolError>(binary)
                   ? std::get<ProtocolError>(binary).message
                   : "client message data needs the clientPublish capability, which this "
                     "server does not offer");
}

void FoxgloveSession::on_text(std::string text) {
  const ClientMessage message = parse_client_message(text);
  if (const auto* error = std::get_if<ProtocolError>(&message)) return status_error(error->message);
  if (const auto* s = std::get_if<Subscribe>(&message)) return handle_subscribe(*s);
  if (const auto* u = std::get_if<Unsubscribe>(&message)) return handle_unsubscribe(*u);
  status_error(
      "advertise/unadvertise need the clientPublish capability, which this server "
      "does not offer");
}

void FoxgloveSession::handle_subscribe(const Subscribe& subscribe) {
  Refusals refused;
  for (const Subscription& s : subscribe.subscriptions) {
    const std::optional<Channel> channel = channel_from_id(s.channel_id);
    if (!channel) {
      refused.add("no channel " + std::to_string(s.channel_id));
      continue;
    }
    if (subscriptions_.count(s.id) != 0) {
      refused.add("subscription id " + std::to_string(s.id) + " is in use");
      continue;
    }
    auto& owner = subscription_of_[static_cast<std::size_t>(*channel)];
    if (owner) {
      refused.add("channel " + std::to_string(s.channel_id) + " already has subscription " +
                  std::to_string(*owner));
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
  if (!refused.empty()) {
    status_error(refused.message("subscribe", subscribe.subscriptions.size()));
  }
}

void FoxgloveSession::handle_unsubscribe(const Unsubscribe& unsubscribe) {
  Refusals refused;
  for (const std::uint32_t id : unsubscribe.subscription_ids) {
    const auto it = subscriptions_.find(id);
    if (it == subscriptions_.end()) {
      refused.add("no subscription " + std::to_string(id));
      continue;
    }
    const auto index = static_cast<std::size_t>(it->second);
    channels_.fetch_and(~(1u << static_cast<unsigned>(index)));
    subscription_of_[index].reset();
    connection_.discard(index);  // Nothing more of the channel goes out.
    subscriptions_.erase(it);
  }
  if (!refused.empty()) {
    status_error(refused.message("unsubscribe", unsubscribe.subscription_ids.size()));
  }
}

void FoxgloveSession::send(const ChannelMessage& message) {
  net::post(connection_.get_executor(), [self = shared_from_this(), message] {
    if (self->subscription_of_[static_cast<std::size_t>(message.channel)]) {
      self->enqueue_message(message);
    }
  });
}

void FoxgloveSession::close_going_away() {
  net::post(connection_.get_executor(), [self = shared_from_this()] {
    self->connection_.close(static_cast<std::uint16_t>(websocket::close_code::going_away),
                            "service shutting down");
  });
}

void FoxgloveSession::enqueue_message(ChannelMessage message) {
  const auto index = static_cast<std::size_t>(message.channel);
  if (!message.payload) return;
  http::WsFrame frame;
  frame.body = std::move(message.payload);
  frame.head = message_data_header(*subscription_of_[index], message.timestamp_ns);
  frame.binary = true;
  frame.key = index;
  if (is_latest_only(message.channel)) {
    connection_.send_latest(index, std::move(frame));  // Replaces an unsent older one.
  } else if (!connection_.send(std::move(frame))) {
    connection_.close(http::kCloseTooFarBehind, "too far behind; resync from REST by seq");
  }
}

void FoxgloveSession::reply(std::string text) {
  if (!connection_.send(http::text_frame(std::move(text)))) {
    connection_.close(static_cast<std::uint16_t>(websocket::close_code::policy_error),
                      "too many unread replies");
  }
}

void FoxgloveSession::status_error(const std::string& message) {
  reply(status(StatusLevel::kError, message));
}

}  // namespace vlpg::server::foxglove
