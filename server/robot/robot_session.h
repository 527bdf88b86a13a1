#ifndef VLPG_SERVER_ROBOT_ROBOT_SESSION_H_
#define VLPG_SERVER_ROBOT_ROBOT_SESSION_H_

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "server/http/json_log.h"
#include "server/http/ws_connection.h"
#include "server/robot/robot_link.h"

namespace vlpg::server::robot {

// The robot link's transport: a larger message limit (a map, a JPEG) and a short idle timeout
// (with the pings, a quiet but live robot answers them and stays; a vanished one is gone in 5 s).
inline http::WsConnectionOptions robot_connection_options() {
  http::WsConnectionOptions o;
  o.read_message_max_bytes = 4 << 20;
  o.idle_timeout = std::chrono::seconds(5);
  o.send_queue_limit = 256;  // Unsent messages to the robot; one more closes with 1008.
  return o;
}

// One robot connection: the link's protocol over a WsConnection (transport, limits, outbox;
// a newer cmd_vel replaces an unsent one). The first message must be a valid "hello" (else an
// error and close 4002); the session then feeds the RobotLink until it closes. Later invalid
// messages get {"op": "error", ...} and change nothing.
class RobotSession : public RobotConnection,
                     public std::enable_shared_from_this<RobotSession>,
                     private http::WsHandler {
 public:
  RobotSession(boost::asio::ip::tcp::socket&& socket, RobotLink& link, http::JsonLog& log,
               http::WsConnectionOptions options);
  ~RobotSession() override;

  // Completes the upgrade 'request' and starts reading.
  void run(boost::beast::http::request<boost::beast::http::string_body> request);

  // RobotConnection; thread-safe.
  void send(std::string message, bool latest_only) override;
  void close(std::uint16_t code, std::string reason) override;

 private:
  // http::WsHandler.
  void on_open() override {}
  void on_text(std::string text) override;
  void on_binary(std::string data) override;
  void on_closed() override { end(); }

  void greet(const Hello& hello);
  void refuse(const RobotProtocolError& error);
  void on_send(std::string message, bool latest_only);
  // Sends 'error' and closes with 'code' after it.
  void close_with(const LinkError& error, std::uint16_t code, std::string reason);
  void end();

  RobotLink& link_;
  http::JsonLog& log_;
  http::WsConnection connection_;
  std::optional<std::uint64_t> session_;  // Set by hello.
  std::uint64_t stale_ = 0;               // Messages the link dropped as stale.
  bool ended_ = false;
};

}  // namespace vlpg::server::robot

#endif  // VLPG_SERVER_ROBOT_ROBOT_SESSION_H_
