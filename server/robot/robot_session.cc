#include "server/robot/robot_session.h"

#include <boost/asio/post.hpp>
#include <utility>

namespace vlpg::server::robot {

namespace websocket = boost::beast::websocket;
namespace net = boost::asio;

namespace {

constexpr std::size_t kCmdVelSlot = 0;  // The one latest-only slot.

std::string error_text(const LinkError& error) { return to_json(ServiceMessage{error}).dump(); }

const char* message_op(const RobotMessage& message) {
  if (std::holds_alternative<Odometry>(message)) return "odometry";
  if (std::holds_alternative<Frame>(message)) return "frame";
  if (std::holds_alternative<DetectionReport>(message)) return "detection";
  return "other";
}

}  // namespace

RobotSession::RobotSession(net::ip::tcp::socket&& socket, RobotLink& link, http::JsonLog& log,
                           http::WsConnectionOptions options)
    : link_(link), log_(log), connection_(std::move(socket), options, 1, *this) {}

RobotSession::~RobotSession() { end(); }

void RobotSession::run(boost::beast::http::request<boost::beast::http::string_body> request) {
  connection_.accept(shared_from_this(), std::move(request));
}

void RobotSession::on_text(std::string text) {
  RobotMessage message;
  try {
    message = parse_robot_message(text);
  } catch (const RobotProtocolError& e) {
    return refuse(e);
  }
  if (const Hello* hello = std::get_if<Hello>(&message)) {
    if (session_) {
      return refuse(RobotProtocolError("already_greeted", "hello is the first message only", "op"));
    }
    return greet(*hello);
  }
  if (!session_) {
    return close_with(LinkError{"hello_first", "the first message must be hello", "op"},
                      kCloseProtocolError, "the first message must be hello");
  }
  const char* const op = message_op(message);
  if (!link_.receive(this, std::move(message))) {
    // Logged at the 1st, 2nd, 4th, 8th ... of a session: a robot whose clock went back sends
    // nothing but stale messages, and one line each would flood the log.
    ++stale_;
    if ((stale_ & (stale_ - 1)) == 0) {
      log_.warn("a robot message stamped before the last of its kind was dropped",
                {{"op", op}, {"session", *session_}, {"stale_messages", stale_}});
    }
  }
}

void RobotSession::on_binary(std::string) {
  refuse(RobotProtocolError("malformed_json", "the robot link carries JSON text frames only"));
}

void RobotSession::refuse(const RobotProtocolError& error) {
  link_.count_invalid();
  const LinkError reply{error.code(), error.what(), error.field()};
  if (!session_) {
    // Not a robot that speaks the link (README "Robot link"): nothing to go on with.
    return close_with(reply, kCloseProtocolError, "the first message must be hello");
  }
  on_send(error_text(reply), false);
}

void RobotSession::greet(const Hello& hello) {
  session_ = link_.attach(shared_from_this(), hello);
  if (!session_) {
    log_.warn("robot refused: another robot is connected",
              {{"name", hello.name}, {"peer", connection_.peer()}});
    return close_with(
        LinkError{"robot_already_connected", "another robot is connected to this service", ""},
        kCloseRobotAlreadyConnected, "another robot is connected");
  }
  log_.info("robot connected", {{"name", hello.name},
                                {"session", *session_},
                                {"peer", connection_.peer()},
                                {"cmd_vel", hello.capabilities.cmd_vel},
                                {"goal_pose", hello.capabilities.goal_pose},
                                {"detections", hello.detections}});
  on_send(to_json(ServiceMessage{Welcome{*session_, 0.1}}).dump(), false);
}

void RobotSession::send(std::string message, bool latest_only) {
  net::post(connection_.get_executor(),
            [self = shared_from_this(), message = std::move(message), latest_only]() mutable {
              self->on_send(std::move(message), latest_only);
            });
}

void RobotSession::close(std::uint16_t code, std::string reason) {
  net::post(connection_.get_executor(),
            [self = shared_from_this(), code, reason = std::move(reason)]() mutable {
              self->end();  // The link stops using this connection before the close handshake.
              self->connection_.close(code, std::move(reason));
            });
}

void RobotSession::on_send(std::string message, bool latest_only) {
  if (latest_only) {
    connection_.send_latest(kCmdVelSlot, http::text_frame(std::move(message)));
  } else if (!connection_.send(http::text_frame(std::move(message)))) {
    log_.warn("robot too far behind; closing", {{"peer", connection_.peer()}});
    end();
    connection_.close(static_cast<std::uint16_t>(websocket::close_code::policy_error),
                      "too far behind");
  }
}

void RobotSession::close_with(const LinkError& error, std::uint16_t code, std::string reason) {
  end();
  connection_.close(code, std::move(reason), http::text_frame(error_text(error)));
}

void RobotSession::end() {
  if (ended_) return;
  ended_ = true;
  if (session_) {
    link_.detach(this);
    log_.info("robot disconnected", {{"session", *session_}, {"peer", connection_.peer()}});
  }
}

}  // namespace vlpg::server::robot
