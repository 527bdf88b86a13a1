#ifndef VLPG_SERVER_HTTP_WS_CONNECTION_H_
#define VLPG_SERVER_HTTP_WS_CONNECTION_H_

#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "server/http/ws_outbox.h"

namespace vlpg::server::http {

struct WsConnectionOptions {
  std::size_t read_message_max_bytes = 64 * 1024;  // Largest peer message (larger: 1009), bytes.
  std::chrono::seconds idle_timeout{60};           // Nothing received for this long closes, s.
  // Ping the peer after idle_timeout / 2 of silence, so a quiet peer that answers stays (a
  // Foxglove viewer or dashboard that only watches); Beast's server default, as before.
  bool keep_alive_pings = true;
  // After close() the socket is stopped (reset) this long later if the close handshake has
  // not finished: a peer that stopped reading would otherwise hold it until idle_timeout,
  // with the close frame stuck behind its unsent data, ms.
  std::chrono::milliseconds close_grace{2000};
  std::size_t send_queue_limit = 1024;  // Unsent queued frames; send() refuses one more, >= 1.

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// What a protocol does with its connection's events; called on the connection's strand.
class WsHandler {
 public:
  virtual ~WsHandler() = default;
  virtual void on_open() = 0;  // The handshake is done; send() works from now.
  virtual void on_text(std::string text) = 0;
  virtual void on_binary(std::string data) = 0;
  // The connection ended (closed by either side, timed out, failed) or its handshake failed;
  // called once. Nothing is sent after it.
  virtual void on_closed() = 0;
};

// One WebSocket connection's transport (Beast chat-multi's websocket_session without the
// chat): the handshake as server (accept) or client (handshake), a read loop that hands each
// message to the WsHandler, one write in flight fed from a WsOutbox, a close that waits for
// the write in flight and stops the socket after close_grace, the idle timeout and message
// size limit. A protocol session holds it as a member and implements WsHandler; the session's
// shared_ptr ('owner') is held by every pending operation, so the session lives as long as its
// I/O. Every member but get_executor() must be called on the strand (the socket's executor).
class WsConnection {
 public:
  using Request = boost::beast::http::request<boost::beast::http::string_body>;
  using Response = boost::beast::http::response<boost::beast::http::string_body>;
  using Decorator = std::function<void(boost::beast::websocket::request_type&)>;

  // 'latest_slots': the protocol's latest-only slots (0 .. n-1) of send_latest(). 'handler'
  // (usually the session that holds this) must outlive the connection.
  WsConnection(boost::asio::ip::tcp::socket&& socket, WsConnectionOptions options,
               std::size_t latest_slots, WsHandler& handler);

  // Server side: completes the upgrade 'request', selecting 'subprotocol' unless empty.
  void accept(std::shared_ptr<void> owner, Request request, std::string subprotocol = "");
  // Server side: answers the upgrade request with 'response' instead and shuts the socket.
  void reject(std::shared_ptr<void> owner, Response response);
  // Client side, on a connected socket: the opening handshake for 'target' at 'host';
  // 'decorate' adds headers (Sec-WebSocket-Protocol, Authorization). response() then holds
  // the server's answer (its selected subprotocol).
  void handshake(std::shared_ptr<void> owner, std::string host, std::string target,
                 Decorator decorate = {});

  // Queues 'frame'. Returns false, queueing nothing, when send_queue_limit frames wait: the
  // protocol chooses how to close. Dropped (returning true) when the connection is not open.
  bool send(WsFrame frame);
  // Replaces the unsent frame of latest-only 'slot' or queues 'frame' there; returns whether
  // an unsent one was replaced.
  bool send_latest(std::size_t slot, WsFrame frame);
  // Drops what is unsent of 'key' (WsOutbox::discard).
  void discard(std::size_t key) { outbox_.discard(key); }
  // Drops what is unsent and closes with 'code' and 'reason' after the write in flight,
  // preceded by 'last' (the message that explains the close) when given. No-op unless open.
  void close(std::uint16_t code, std::string reason, std::optional<WsFrame> last = {});

  bool open() const { return open_; }
  const std::string& peer() const { return peer_; }  // "address:port" of the other side.
  // The code of the peer's close frame; 0 before one arrived.
  std::uint16_t peer_close_code() const { return ws_.reason().code; }
  const boost::beast::websocket::response_type& response() const { return response_; }
  boost::asio::any_io_executor get_executor() { return ws_.get_executor(); }

 private:
  void configure(boost::beast::role_type role);
  void on_handshake(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void do_write();
  void on_write(boost::beast::error_code ec, std::size_t bytes);
  void do_close();
  void start_grace_timer();
  void stop_socket();
  void end();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  WsConnectionOptions options_;
  WsHandler& handler_;
  std::weak_ptr<void> owner_;
  std::string peer_;
  boost::beast::flat_buffer buffer_;
  WsOutbox outbox_;
  std::optional<WsFrame> in_flight_;
  boost::asio::steady_timer grace_timer_;
  Response rejection_;
  boost::beast::websocket::response_type response_;
  std::optional<WsFrame> last_;  // Sent before the close frame.
  bool open_ = false;            // Handshake done, close() not called, no failure.
  bool writing_ = false;
  bool closing_ = false;  // close() was called; the close frame follows the writes.
  bool ended_ = false;
  std::uint16_t close_code_ = 0;
  std::string close_reason_;
};

}  // namespace vlpg::server::http

#endif  // VLPG_SERVER_HTTP_WS_CONNECTION_H_
