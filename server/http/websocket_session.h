#ifndef VLPG_SERVER_HTTP_WEBSOCKET_SESSION_H_
#define VLPG_SERVER_HTTP_WEBSOCKET_SESSION_H_

#include <array>
#include <atomic>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>

#include "server/http/stream_hub.h"

namespace vlpg::server::http {

struct WebsocketSessionOptions {
  std::size_t read_message_max_bytes = 64 * 1024;  // Largest client message, bytes.
  std::chrono::seconds idle_timeout{60};           // No traffic for this long closes, s.
};

// One dashboard stream client (Beast chat-multi's websocket_session). Runs on its socket's
// strand; send() and close_going_away() may be called from any thread. One write is in
// flight at a time; pending messages wait in a queue bounded as StreamHub describes.
//
// The client sends {"subscribe": ["pose", "events", ...]} (replacing its set) and receives
// {"type": "subscribed", "topics": [...]} or {"type": "error", "error": {"code", "message"}}.
class WebsocketSession : public std::enable_shared_from_this<WebsocketSession> {
 public:
  WebsocketSession(boost::asio::ip::tcp::socket&& socket, std::shared_ptr<StreamHub> hub,
                   WebsocketSessionOptions options);
  ~WebsocketSession();

  // Completes the upgrade 'request' and starts reading.
  void run(boost::beast::http::request<boost::beast::http::string_body> request);

  bool subscribed(StreamTopic topic) const {
    return (topics_.load(std::memory_order_relaxed) & (1u << static_cast<unsigned>(topic))) != 0;
  }
  // Queues 'message' (an already serialized frame) for 'topic'; thread-safe.
  void send(StreamTopic topic, std::shared_ptr<const std::string> message);
  // Closes with 1001 (going away) after the write in flight; thread-safe.
  void close_going_away();

 private:
  // A queued frame: a sequenced or control message, or a marker for latest_[topic].
  struct Pending {
    bool latest_marker = false;
    StreamTopic topic = StreamTopic::kEvents;
    std::shared_ptr<const std::string> message;
  };

  void on_accept(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void handle_client_message(const std::string& text);
  void on_send(StreamTopic topic, std::shared_ptr<const std::string> message);
  void enqueue_control(std::string message);
  void do_write();
  void on_write(boost::beast::error_code ec, std::size_t bytes);
  void do_close(std::uint16_t code, std::string reason);
  void on_close(boost::beast::error_code ec);

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer buffer_;
  std::shared_ptr<StreamHub> hub_;
  WebsocketSessionOptions options_;
  std::atomic<std::uint32_t> topics_{0};  // Bit i: subscribed to StreamTopic(i).
  std::deque<Pending> queue_;
  std::array<std::shared_ptr<const std::string>, kStreamTopicCount> latest_;
  std::size_t queued_sequenced_ = 0;  // Non-marker entries of queue_.
  std::shared_ptr<const std::string> in_flight_;
  bool open_ = false;     // Accepted and not yet closing.
  bool writing_ = false;  // A write is in flight.
  bool close_after_write_ = false;
  std::uint16_t close_code_ = 0;
  std::string close_reason_;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_WEBSOCKET_SESSION_H_
