#ifndef VLPG_SERVER_FOXGLOVE_FOXGLOVE_SESSION_H_
#define VLPG_SERVER_FOXGLOVE_FOXGLOVE_SESSION_H_

#include <array>
#include <atomic>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

#include "server/foxglove/foxglove_bridge.h"
#include "server/foxglove/foxglove_channel.h"
#include "server/foxglove/foxglove_protocol.h"
#include "server/http/ws_connection.h"

namespace vlpg::server::foxglove {

// One Foxglove WebSocket protocol v1 client: the protocol over a WsConnection (transport,
// limits, outbox). send() and close_going_away() may be called from any thread; the rest runs
// on the socket's strand. A subscribed latest-only channel keeps at most its newest unsent
// message (as the dashboard stream); events and replies queue up to the bridge's
// event_queue_limit (one more event closes with 4008, as the dashboard). A malformed or
// unsupported client message gets one status message of level error, however many of its
// entries were refused; the connection stays up.
class FoxgloveSession : public std::enable_shared_from_this<FoxgloveSession>,
                        private http::WsHandler {
 public:
  // 'options'.send_queue_limit is replaced by the bridge's event_queue_limit.
  FoxgloveSession(boost::asio::ip::tcp::socket&& socket, std::shared_ptr<FoxgloveBridge> bridge,
                  http::WsConnectionOptions options);
  ~FoxgloveSession();

  // Accepts the upgrade 'request' with subprotocol foxglove.websocket.v1 (answers 400 when the
  // client did not offer it), then sends serverInfo and advertise and starts reading.
  void run(boost::beast::http::request<boost::beast::http::string_body> request);

  bool subscribed(Channel channel) const {
    return (channels_.load(std::memory_order_relaxed) & (1u << static_cast<unsigned>(channel))) !=
           0;
  }
  // Queues 'message' for the subscriber of its channel; thread-safe.
  void send(const ChannelMessage& message);
  // Closes with 1001 (going away) after the write in flight; thread-safe.
  void close_going_away();

 private:
  // http::WsHandler.
  void on_open() override;
  void on_text(std::string text) override;
  void on_binary(std::string data) override;
  void on_closed() override;

  void handle_subscribe(const Subscribe& subscribe);
  void handle_unsubscribe(const Unsubscribe& unsubscribe);
  void enqueue_message(ChannelMessage message);
  void reply(std::string text);
  void status_error(const std::string& message);

  std::shared_ptr<FoxgloveBridge> bridge_;
  http::WsConnection connection_;
  std::atomic<std::uint32_t> channels_{0};  // Bit i: Channel(i) has a subscription.
  std::unordered_map<std::uint32_t, Channel> subscriptions_;  // Subscription id -> channel.
  std::array<std::optional<std::uint32_t>, kChannelCount> subscription_of_{};
};

}  // namespace vlpg::server::foxglove

#endif  // VLPG_SERVER_FOXGLOVE_FOXGLOVE_SESSION_H_
