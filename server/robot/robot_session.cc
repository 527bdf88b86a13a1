#include "server/robot/robot_session.h"

#include <boost/asio/post.hpp>
#include <utility>

#include "server/cli/version.h"
#include "server/http/api_error.h"

namespace vlpg::server::robot {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;

RobotSession::RobotSession(net::ip::tcp::socket&& socket, RobotLink& link, http::JsonLog& log,
                           RobotSessionOptions options)
    : ws_(std::move(socket)), link_(link), log_(log), options_(options) {
  beast::error_code ec;
  const auto endpoint = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
  if (!ec) peer_ = endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

RobotSession::~RobotSession() { end(); }

void RobotSession::run(beast::http::request<beast::http::string_body> request) {
  websocket::stream_base::timeout timeout =
      websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeout.idle_timeout = options_.idle_timeout;
  timeout.keep_alive_pings = true;  // A quiet but live robot answers pings and stays.
  ws_.set_option(timeout);
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
    res.set(beast::http::field::server, std::string("vlpg-nav/") + version());
  }));
  ws_.read_message_max(options_.read_message_max_bytes);
  ws_.async_accept(request,
                   beast::bind_front_handler(&RobotSession::on_accept, shared_from_this()));
}

void RobotSession::on_accept(beast::error_code ec) {
  if (ec) return;
  open_ = true;
  do_read();
}

void RobotSession::do_read() {
  ws_.async_read(buffer_, beast::bind_front_handler(&RobotSession::on_read, shared_from_this()));
}

void RobotSession::on_read(beast::error_code ec, std::size_t) {
  if (ec) {
    // Closed by the robot, timed out, or a message over the limit (Beast fails it with 1009).
    open_ = false;
    end();
    return;
  }
  const std::string text = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  handle(text);
  if (open_) do_read();
}

void RobotSession::handle(const std::string& text) {
  try {
    RobotMessage message = parse_robot_message(text);
    if (const Hello* hello = std::get_if<Hello>(&message)) {
      if (session_)
        throw http::ApiError(409, "already_greeted", "hello is the first message only", "op");
      session_ = link_.attach(shared_from_this(), *hello);
      if (!session_) {
        log_.warn("robot refused: another robot is connected",
                  {{"name", hello->name}, {"peer", peer_}});
        on_send(to_json(ServiceMessage{LinkError{"robot_already_connected",
                                                 "another robot is connected to this service", ""}})
                    .dump(),
                false);
        do_close(kCloseRobotAlreadyConnected, "another robot is connected");
        return;
      }
      log_.info("robot connected", {{"name", hello->name},
                                    {"session", *session_},
                                    {"peer", peer_},
                                    {"cmd_vel", hello->capabilities.cmd_vel},
                                    {"goal_pose", hello->capabilities.goal_pose}});
      on_send(to_json(ServiceMessage{Welcome{*session_, 0.1}}).dump(), false);
      return;
    }
    if (!session_) {
      on_send(
          to_json(ServiceMessage{LinkError{"hello_first", "the first message must be hello", "op"}})
              .dump(),
          false);
      do_close(kCloseProtocolError, "the first message must be hello");
      return;
    }
    link_.receive(this, std::move(message));
  } catch (const http::ApiError& e) {
    link_.count_invalid();
    on_send(to_json(ServiceMessage{LinkError{e.code(), e.what(), e.field()}}).dump(), false);
  }
}

void RobotSession::send(std::string message, bool latest_only) {
  net::post(ws_.get_executor(),
            beast::bind_front_handler(&RobotSession::on_send, shared_from_this(),
                                      std::move(message), latest_only));
}

void RobotSession::close(std::uint16_t code, std::string reason) {
  net::post(ws_.get_executor(),
            [self = shared_from_this(), code, reason = std::move(reason)]() mutable {
              self->do_close(code, std::move(reason));
            });
}

void RobotSession::on_send(std::string message, bool latest_only) {
  if (!open_) return;
  if (latest_only) {
    latest_cmd_vel_ = std::move(message);
  } else {
    if (queue_.size() >= options_.send_queue_limit) {
      log_.warn("robot too far behind; closing", {{"peer", peer_}});
      do_close(static_cast<std::uint16_t>(websocket::close_code::policy_error), "too far behind");
      return;
    }
    queue_.push_back(std::move(message));
  }
  if (!writing_) do_write();
}

void RobotSession::do_write() {
  if (latest_cmd_vel_) {
    in_flight_ = std::move(*latest_cmd_vel_);
    latest_cmd_vel_.reset();
  } else if (!queue_.empty()) {
    in_flight_ = std::move(queue_.front());
    queue_.pop_front();
  } else {
    return;
  }
  writing_ = true;
  ws_.text(true);
  ws_.async_write(net::buffer(in_flight_),
                  beast::bind_front_handler(&RobotSession::on_write, shared_from_this()));
}

void RobotSession::on_write(beast::error_code ec, std::size_t) {
  writing_ = false;
  if (ec) {
    open_ = false;
    queue_.clear();
    latest_cmd_vel_.reset();
    end();
    return;
  }
  if (close_after_write_) {
    close_after_write_ = false;
    ws_.async_close(
        websocket::close_reason(static_cast<websocket::close_code>(close_code_), close_reason_),
        [self = shared_from_this()](beast::error_code) { self->end(); });
    return;
  }
  if (open_) do_write();
}

void RobotSession::do_close(std::uint16_t code, std::string reason) {
  if (!open_) return;
  open_ = false;
  end();  // The link stops using this connection before the close handshake.
  queue_.clear();
  latest_cmd_vel_.reset();
  if (writing_) {
    close_after_write_ = true;
    close_code_ = code;
    close_reason_ = std::move(reason);
    return;
  }
  ws_.async_close(websocket::close_reason(static_cast<websocket::close_code>(code), reason),
                  [self = shared_from_this()](beast::error_code) {});
}

void RobotSession::end() {
  if (ended_) return;
  ended_ = true;
  if (session_) {
    link_.detach(this);
    log_.info("robot disconnected", {{"session", *session_}, {"peer", peer_}});
  }
}

}  // namespace vlpg::server::robot
