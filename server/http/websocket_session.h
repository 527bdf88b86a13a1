#ifndef VLPG_SERVER_HTTP_WEBSOCKET_SESSION_H_
#define VLPG_SERVER_HTTP_WEBSOCKET_SESSION_H_

#include <atomic>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http.hpp>
#include <cstdint>
#include <memory>
#include <string>

#include "server/http/stream_hub.h"
#include "server/http/ws_connection.h"

namespace vlpg::server::http {

// One dashboard stream client: the stream's protocol over a WsConnection (transport, limits,
// outbox). send() and close_going_away() may be called from any thread; the rest runs on the
// socket's strand. Latest-only topics keep their newest unsent message; sequenced messages and
// replies queue up to the hub's event_queue_limit (one more closes, as StreamHub describes).
//
// The client sends {"subscribe": ["pose", "events", ...]} (replacing its set) and receives
// {"type": "subscribed", "topics": [...]} or {"type": "error", "error": {"code", "message"}}.
class WebsocketSession : public std::enable_shared_from_this<WebsocketSession>, private WsHandler {
 public:
  // 'options'.send_queue_limit is replaced by the hub's event_queue_limit.
  WebsocketSession(boost::asio::ip::tcp::socket&& socket, std::shared_ptr<StreamHub> hub,
                   WsConnectionOptions options);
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
  // WsHandler.
  void on_open() override;
  void on_text(std::string text) override;
  void on_binary(std::string data) override;
  void on_closed() override;

  void on_send(StreamTopic topic, std::shared_ptr<const std::string> message);
  void reply(std::string message);

  std::shared_ptr<StreamHub> hub_;
  WsConnection connection_;
  std::atomic<std::uint32_t> topics_{0};  // Bit i: subscribed to StreamTopic(i).
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_WEBSOCKET_SESSION_H_
