#ifndef VLPG_SERVER_FOXGLOVE_FOXGLOVE_SESSION_H_
#define VLPG_SERVER_FOXGLOVE_FOXGLOVE_SESSION_H_

#include <array>
#include <atomic>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

#include "server/foxglove/foxglove_bridge.h"
#include "server/foxglove/foxglove_channel.h"
#include "server/foxglove/foxglove_protocol.h"

namespace vlpg::server::foxglove {

struct FoxgloveSessionOptions {
  std::size_t read_message_max_bytes = 64 * 1024;  // Largest client message, bytes.
  std::chrono::seconds idle_timeout{60};           // No traffic for this long closes, s.
};

// One Foxglove WebSocket protocol v1 client (Beast chat-multi's websocket_session). Runs on
// its socket's strand; send() and close_going_away() may be called from any thread. One write
// is in flight at a time; a subscribed latest-only channel keeps at most its newest unsent
// message (as the dashboard stream), events queue up to the bridge's event_queue_limit (one
// more closes with 4008, as the dashboard). A malformed or unsupported client message gets a
// status message of level error; the connection stays up.
class FoxgloveSession : public std::enable_shared_from_this<FoxgloveSession> {
 public:
  FoxgloveSession(boost::asio::ip::tcp::socket&& socket, std::shared_ptr<FoxgloveBridge> bridge,
                  FoxgloveSessionOptions options);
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
  // A queued frame: a control text, a sequenced message, or a marker for latest_[channel].
  struct Pending {
    enum class Kind { kControl, kMessage, kLatestMarker } kind = Kind::kControl;
    Channel channel = Channel::kEvents;
    std::shared_ptr<const std::string> text;  // kControl.
    ChannelMessage message;                   // kMessage.
  };

  void reject(std::string reason);
  void on_accept(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void handle_text(const std::string& text);
  void handle_subscribe(const Subscribe& subscribe);
  void handle_unsubscribe(const Unsubscribe& unsubscribe);
  void on_send(ChannelMessage message);
  void enqueue_message(ChannelMessage message);
  void enqueue_control(std::string text);
  void status_error(const std::string& message);
  void do_write();
  void on_write(boost::beast::error_code ec, std::size_t bytes);
  void do_close(std::uint16_t code, std::string reason);
  void drop_pending();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer buffer_;
  std::shared_ptr<FoxgloveBridge> bridge_;
  FoxgloveSessionOptions options_;
  std::atomic<std::uint32_t> channels_{0};  // Bit i: Channel(i) has a subscription.
  std::unordered_map<std::uint32_t, Channel> subscriptions_;  // Subscription id -> channel.
  std::array<std::optional<std::uint32_t>, kChannelCount> subscription_of_{};
  std::deque<Pending> queue_;
  std::array<std::optional<ChannelMessage>, kChannelCount> latest_;
  std::size_t queued_ = 0;  // Non-marker entries of queue_.
  std::string header_;      // Of the Message Data frame in flight.
  std::shared_ptr<const std::string> in_flight_;
  boost::beast::http::response<boost::beast::http::string_body> rejection_;
  bool open_ = false;
  bool writing_ = false;
  bool close_after_write_ = false;
  std::uint16_t close_code_ = 0;
  std::string close_reason_;
};

}  // namespace vlpg::server::foxglove

#endif  // VLPG_SERVER_FOXGLOVE_FOXGLOVE_SESSION_H_
