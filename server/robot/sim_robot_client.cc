#include "server/robot/sim_robot_client.h"

#include <boost/asio/connect.hpp>
#include <opencv2/imgcodecs.hpp>
#include <utility>
#include <vector>

#include "server/cli/version.h"

namespace vlpg::server::robot {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using SteadyClock = std::chrono::steady_clock;

SimRobotClient::SimRobotClient(SimulatedRobot& robot, SimRobotClientOptions options,
                               http::JsonLog& log)
    : robot_(robot), options_(std::move(options)), log_(log) {}

void SimRobotClient::run() {
  signals_.async_wait([this](beast::error_code ec, int signal) {
    if (ec) return;
    log_.info("stopping", {{"signal", signal}});
    shut_down();
  });
  next_step_ = SteadyClock::now();
  schedule_step();
  do_connect();
  io_.run();
  log_.info("stopped", {{"robot_time_s", robot_.now_s()}, {"dropped_messages", dropped_}});
}

void SimRobotClient::shut_down() {
  stopping_ = true;
  step_timer_.cancel();
  reconnect_timer_.cancel();
  signals_.cancel();
  robot_.stop();
  if (link_ && link_->open) {
    link_->open = false;
    link_->ws.async_close(websocket::close_code::going_away, [link = link_](beast::error_code) {});
  } else if (link_) {
    beast::get_lowest_layer(link_->ws).cancel();
  }
}

void SimRobotClient::do_connect() {
  if (stopping_) return;
  link_ = std::make_shared<Link>(io_);
  resolver_.async_resolve(
      options_.host, options_.port,
      [this, link = link_](beast::error_code ec, net::ip::tcp::resolver::results_type results) {
        if (ec) return lost(link, "cannot resolve " + options_.host, ec);
        beast::get_lowest_layer(link->ws).expires_after(std::chrono::seconds(5));
        beast::get_lowest_layer(link->ws).async_connect(
            results, [this, link](beast::error_code ec2, const net::ip::tcp::endpoint&) {
              on_connect(link, ec2);
            });
      });
}

void SimRobotClient::on_connect(const LinkPtr& link, beast::error_code ec) {
  if (ec) return lost(link, "cannot connect", ec);
  beast::get_lowest_layer(link->ws).expires_never();
  websocket::stream_base::timeout timeout =
      websocket::stream_base::timeout::suggested(beast::role_type::client);
  timeout.idle_timeout = std::chrono::seconds(5);
  timeout.keep_alive_pings = true;
  link->ws.set_option(timeout);
  link->ws.read_message_max(1 << 20);
  link->ws.set_option(websocket::stream_base::decorator([token = options_.token](auto& req) {
    req.set(beast::http::field::user_agent, std::string("vlpg-nav-sim-robot/") + version());
    if (!token.empty()) req.set(beast::http::field::authorization, "Bearer " + token);
  }));
  link->ws.async_handshake(link->response, options_.host + ":" + options_.port, options_.path,
                           [this, link](beast::error_code e) { on_handshake(link, e); });
}

void SimRobotClient::on_handshake(const LinkPtr& link, beast::error_code ec) {
  if (ec) {
    const unsigned status = link->response.result_int();
    return lost(
        link, status ? "handshake refused with HTTP " + std::to_string(status) : "handshake failed",
        ec);
  }
  link->open = true;
  log_.info("connected",
            {{"host", options_.host}, {"port", options_.port}, {"path", options_.path}});
  send(Hello{options_.name, kProtocolVersion, robot_.capabilities(), !options_.pixels_only}, false);
  send_map();
  do_read(link);
}

void SimRobotClient::do_read(const LinkPtr& link) {
  link->ws.async_read(link->buffer, [this, link](beast::error_code ec, std::size_t) {
    if (ec) return lost(link, "link closed", ec);
    const std::string text = beast::buffers_to_string(link->buffer.data());
    link->buffer.consume(link->buffer.size());
    if (link == link_) handle(text);
    if (link->open) do_read(link);
  });
}

void SimRobotClient::handle(const std::string& text) {
  ServiceMessage message;
  try {
    message = parse_service_message(text);
  } catch (const std::exception& e) {
    log_.warn("ignored a message the service sent", {{"error", e.what()}});
    return;
  }
  if (const auto* c = std::get_if<VelocityCommand>(&message)) {
    robot_.command_velocity(c->command);
    last_command_s_ = robot_.now_s();
  } else if (std::holds_alternative<Stop>(message)) {
    robot_.stop();
  } else if (const auto* t = std::get_if<DetectTarget>(&message)) {
    if (options_.pixels_only) return;  // No detector here; the hello said so.
    target_ = t->object;
    log_.info("detecting", {{"object", target_ ? *target_ : "nothing"}});
  } else if (const auto* g = std::get_if<NavigateToPose>(&message)) {
    // This robot has no navigation stack of its own (its hello offers cmd_vel only).
    send(NavigationFeedback{g->goal_id, NavigationStatus::kFailed, 0.0}, false);
  } else if (const auto* w = std::get_if<Welcome>(&message)) {
    log_.info("welcomed", {{"session", w->session}});
  } else if (const auto* e = std::get_if<LinkError>(&message)) {
    log_.warn("the service refused a message",
              {{"code", e->code}, {"message", e->message}, {"field", e->field}});
  }
}

void SimRobotClient::send(const RobotMessage& message, bool droppable) {
  if (!link_ || !link_->open) return;
  if (droppable && link_->queue.size() >= options_.queue_limit) {
    ++dropped_;
    return;
  }
  link_->queue.push_back(to_json(message).dump());
  if (!link_->writing) do_write(link_);
}

void SimRobotClient::do_write(const LinkPtr& link) {
  if (link->queue.empty() || !link->open) return;
  link->in_flight = std::move(link->queue.front());
  link->queue.pop_front();
  link->writing = true;
  link->ws.text(true);
  link->ws.async_write(net::buffer(link->in_flight),
                       [this, link](beast::error_code ec, std::size_t) {
                         link->writing = false;
                         if (ec) return lost(link, "write failed", ec);
                         do_write(link);
                       });
}

void SimRobotClient::lost(const LinkPtr& link, const std::string& why, beast::error_code ec) {
  if (link != link_) return;  // A late completion of an earlier connection.
  const bool was_open = link->open;
  link->open = false;
  link->queue.clear();
  link_.reset();
  robot_.stop();
  if (stopping_) return;
  if (was_open) {
    log_.warn("link lost; reconnecting", {{"why", why}, {"error", ec.message()}});
  } else {
    log_.warn("not connected; retrying", {{"why", why}, {"error", ec.message()}});
  }
  reconnect_timer_.expires_after(std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(options_.reconnect_s)));
  reconnect_timer_.async_wait([this](beast::error_code e) {
    if (!e) do_connect();
  });
}

void SimRobotClient::schedule_step() {
  next_step_ += std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(robot_.control_period_s() / options_.rate));
  const SteadyClock::time_point now = SteadyClock::now();
  if (next_step_ < now - std::chrono::seconds(1)) next_step_ = now;  // Far behind: do not race.
  step_timer_.expires_at(next_step_);
  step_timer_.async_wait([this](beast::error_code ec) {
    if (ec || stopping_) return;
    step();
    schedule_step();
  });
}

void SimRobotClient::step() {
  if (robot_.now_s() - last_command_s_ > options_.command_timeout_s) robot_.stop();
  robot_.step();
  const double now = robot_.now_s();
  // The detection first: the service ticks its controller on the odometry that follows.
  if (target_) {
    const RobotObservation seen = robot_.observe(*target_);
    send(DetectionReport{seen.stamp_s, *target_, seen.camera_pose, seen.detection}, true);
  }
  send(Odometry{now, robot_.state(), robot_.true_pose()}, true);
  if (robot_.occupancy_version() != map_sent_ && now + 1e-9 >= next_map_s_) send_map();
  if (now + 1e-9 >= next_frame_s_) {
    next_frame_s_ = now + options_.frame_period_s;
    std::vector<unsigned char> jpeg;
    cv::imencode(".jpg", robot_.render_frame(), jpeg,
                 {cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality});
    // The camera pose is the robot's estimate at capture, as a real robot's TF gives it.
    send(Frame{now, std::string(jpeg.begin(), jpeg.end()), robot_.state().pose}, true);
  }
}

void SimRobotClient::send_map() {
  next_map_s_ = robot_.now_s() + options_.map_period_s;
  map_sent_ = robot_.occupancy_version();
  send(MapUpdate{robot_.now_s(), robot_.occupancy()}, false);
}

}  // namespace vlpg::server::robot
