#ifndef VLPG_SERVER_ROBOT_ROBOT_SESSION_H_
#define VLPG_SERVER_ROBOT_ROBOT_SESSION_H_

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "server/http/json_log.h"
#include "server/robot/robot_link.h"

namespace vlpg::server::robot {

struct RobotSessionOptions {
  std::size_t read_message_max_bytes = 4 << 20;  // Largest robot message (a map, a JPEG), bytes.
  std::chrono::seconds idle_timeout{5};  // No traffic (pings included) for this long: gone, s.
  std::size_t send_queue_limit = 256;    // Unsent messages to the robot; one more closes.
};

// One robot connection (the Beast chat-multi websocket_session shape): runs on its socket's
// strand, one write in flight, a bounded queue in which a newer cmd_vel replaces an unsent one.
// The first message must be "hello"; the session then feeds the RobotLink until it closes.
// Invalid messages get {"op": "error", ...} and change nothing.
class RobotSession : public RobotConnection, public std::enable_shared_from_this<RobotSession> {
 public:
  RobotSession(boost::asio::ip::tcp::socket&& socket, RobotLink& link, http::JsonLog& log,
               RobotSessionOptions options);
  ~RobotSession() override;

  // Completes the upgrade 'request' and starts reading.
  void run(boost::beast::http::request<boost::beast::http::string_body> request);

  void send(std::string message, bool latest_only) override;
  void close(std::uint16_t code, std::string reason) override;

 private:
  void on_accept(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void handle(const std::string& text);
  void on_send(std::string message, bool latest_only);
  void do_write();
  void on_write(boost::beast::error_code ec, std::size_t bytes);
  void do_close(std::uint16_t code, std::string reason);
  void end();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer buffer_;
  RobotLink& link_;
  http::JsonLog& log_;
  RobotSessionOptions options_;
  std::optional<std::uint64_t> session_;  // Set by hello.
  std::string peer_;
  std::deque<std::string> queue_;
  std::optional<std::string> latest_cmd_vel_;  // Sent before the queue's head.
  std::string in_flight_;
  bool open_ = false;
  bool writing_ = false;
  bool close_after_write_ = false;
  std::uint16_t close_code_ = 0;
  std::string close_reason_;
  bool ended_ = false;
};

}  // namespace vlpg::server::robot

#endif  // VLPG_SERVER_ROBOT_ROBOT_SESSION_H_
