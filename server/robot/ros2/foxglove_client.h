#ifndef VLPG_SERVER_ROBOT_ROS2_FOXGLOVE_CLIENT_H_
#define VLPG_SERVER_ROBOT_ROS2_FOXGLOVE_CLIENT_H_

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "server/http/json_log.h"
#include "server/http/ws_connection.h"
#include "server/robot/ros2/foxglove_client_protocol.h"

namespace vlpg::server::robot::ros2 {

// A bridge address that is not ws://host:port[/path].
class BridgeUrlError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct BridgeUrl {
  std::string host;
  std::string port;
  std::string target = "/";
};
// Parses 'url' ("ws://robot:8765"); the port defaults to foxglove_bridge's 8765.
BridgeUrl parse_bridge_url(const std::string& url);

struct FoxgloveClientOptions {
  std::string url = "ws://127.0.0.1:8765";  // foxglove_bridge's address.
  // Reconnect backoff: the first retry after 'reconnect_min', doubling to 'reconnect_max'; a
  // connection that reached serverInfo starts over from the minimum.
  std::chrono::milliseconds reconnect_min{250};
  std::chrono::milliseconds reconnect_max{5000};
  std::chrono::milliseconds connect_timeout{5000};  // TCP connect + WebSocket handshake.
  http::WsConnectionOptions connection = default_connection();

  // 16 MiB messages (a SLAM map of 4000 x 4000 cells), a 10 s idle timeout with pings.
  static http::WsConnectionOptions default_connection();
  // Throws std::invalid_argument (BridgeUrlError for the url) naming the field.
  void validate() const;
};

// What the client reports; called on the client's io_context thread.
class FoxgloveClientListener {
 public:
  virtual ~FoxgloveClientListener() = default;
  virtual void on_connected(const ServerInfo& info) = 0;  // serverInfo arrived.
  virtual void on_advertise(const Advertise& advertise) = 0;
  virtual void on_unadvertise(const Unadvertise& unadvertise) = 0;
  virtual void on_status(const ServerStatus& status) = 0;
  virtual void on_message(const MessageData& message) = 0;
  // The connection ended; 'why' for the log. A reconnect is scheduled.
  virtual void on_disconnected(const std::string& why) = 0;
};

// A Foxglove WebSocket protocol client (subprotocol foxglove.websocket.v1) that stays connected:
// it reconnects with backoff whenever the bridge is unreachable or the connection drops. Runs
// on one io_context, driven by one thread; every member but start() and stop() is called on it.
class FoxgloveClient {
 public:
  // 'listener' and 'log' must outlive the client; so must 'io' and the thread running it.
  FoxgloveClient(boost::asio::io_context& io, FoxgloveClientOptions options,
                 FoxgloveClientListener& listener, http::JsonLog& log);
  ~FoxgloveClient();

  void start();  // Posts the first connection attempt.
  void stop();   // Posts a close and stops reconnecting; io.run() then returns.

  bool connected() const;
  // Queues a text frame; false when not connected or the send queue is full.
  bool send_text(std::string text);
  // Queues a binary frame; 'latest_slot' >= 0 replaces an unsent frame of that slot instead.
  bool send_binary(std::string frame, int latest_slot = -1);
  std::uint64_t connections() const { return connections_; }

 private:
  class Connection;

  void do_connect();
  void on_connect(const std::shared_ptr<Connection>& c, boost::system::error_code ec);
  void on_open(Connection* c);
  void on_text(Connection* c, const std::string& text);
  void on_binary(Connection* c, const std::string& data);
  void on_closed(Connection* c, const std::string& why);
  void schedule_reconnect();

  boost::asio::io_context& io_;
  FoxgloveClientOptions options_;
  BridgeUrl url_;
  FoxgloveClientListener& listener_;
  http::JsonLog& log_;
  boost::asio::ip::tcp::resolver resolver_;
  boost::asio::steady_timer retry_timer_;
  std::shared_ptr<Connection> connection_;  // The current attempt or connection.
  std::chrono::milliseconds backoff_;
  bool stopping_ = false;
  bool greeted_ = false;  // serverInfo arrived on the current connection.
  std::uint64_t connections_ = 0;
};

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_FOXGLOVE_CLIENT_H_
