#ifndef VLPG_SERVER_ROBOT_SIM_ROBOT_CLIENT_H_
#define VLPG_SERVER_ROBOT_SIM_ROBOT_CLIENT_H_

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "core/sim/simulated_robot.h"
#include "server/http/json_log.h"
#include "server/robot/robot_protocol.h"

namespace vlpg::server::robot {

struct SimRobotClientOptions {
  std::string host = "127.0.0.1";     // The service's address ...
  std::string port = "8080";          // ... port ...
  std::string path = kRobotLinkPath;  // ... and robot-link path.
  std::string token;                  // Bearer token of the service, if it has one.
  std::string name = "sim-robot";     // Said in hello.
  double rate = 1.0;                  // Simulated seconds per wall second, > 0.
  double frame_period_s = 0.2;        // JPEG frames this often, robot time, s.
  // A robot as a real one is (--pixels-only): odometry with its noise, the map its range sensor
  // builds (the robot is made with SimulatedRobotOptions::slam), JPEG frames and cmd_vel; no
  // detections (its hello offers none, so the service detects in its frames). The true pose
  // still goes out as odometry's "ground_truth", which only the service's scorer reads.
  bool pixels_only = false;
  double map_period_s = 1.0;  // A grown map is sent at most this often, robot time, s.
  int jpeg_quality = 70;      // 1..100.
  // No cmd_vel for this long (robot time) stops the robot: a lost service must not leave it
  // driving (the watchdog every real base has).
  double command_timeout_s = 0.5;
  double reconnect_s = 1.0;      // Wall time between connection attempts, s.
  std::size_t queue_limit = 64;  // Unsent messages; odometry and frames beyond it are dropped.
};

// `vlpg-nav sim-robot`: the simulated robot as a separate process that speaks only the robot
// link. It steps its unicycle in (rate x) real time, streams odometry (with the ground truth, as
// a simulator may), its detections of the phrase the service asks for (not with pixels_only),
// its map when it grows and JPEG frames with the camera pose, obeys cmd_vel and stop, and
// reconnects whenever the link drops. One thread; run() returns on SIGINT or SIGTERM.
class SimRobotClient {
 public:
  SimRobotClient(SimulatedRobot& robot, SimRobotClientOptions options, http::JsonLog& log);
  void run();

 private:
  // One connection attempt: the stream and its write queue, kept alive by its handlers, so a
  // dropped link's late completions find their own (closed) stream, never the next one.
  struct Link {
    explicit Link(boost::asio::io_context& io) : ws(io) {}
    boost::beast::websocket::stream<boost::beast::tcp_stream> ws;
    boost::beast::websocket::response_type response;
    boost::beast::flat_buffer buffer;
    std::deque<std::string> queue;
    std::string in_flight;
    bool writing = false;
    bool open = false;  // Handshake done and not yet lost.
  };
  using LinkPtr = std::shared_ptr<Link>;

  void do_connect();
  void on_connect(const LinkPtr& link, boost::beast::error_code ec);
  void on_handshake(const LinkPtr& link, boost::beast::error_code ec);
  void do_read(const LinkPtr& link);
  void handle(const std::string& text);
  void send(const RobotMessage& message, bool droppable);
  void do_write(const LinkPtr& link);
  void lost(const LinkPtr& link, const std::string& why, boost::beast::error_code ec);
  void schedule_step();
  void step();
  void send_map();  // The robot's map now; the next one no sooner than map_period_s.
  void shut_down();

  SimulatedRobot& robot_;
  SimRobotClientOptions options_;
  http::JsonLog& log_;
  boost::asio::io_context io_;
  boost::asio::ip::tcp::resolver resolver_{io_};
  boost::asio::steady_timer step_timer_{io_};
  boost::asio::steady_timer reconnect_timer_{io_};
  boost::asio::signal_set signals_{io_, SIGINT, SIGTERM};
  LinkPtr link_;  // The current connection, or null between attempts.
  bool stopping_ = false;
  std::optional<std::string> target_;
  double last_command_s_ = -1e9;
  double next_frame_s_ = 0.0;
  double next_map_s_ = 0.0;
  std::uint64_t map_sent_ = 0;  // The occupancy_version() last sent.
  std::uint64_t dropped_ = 0;
  std::chrono::steady_clock::time_point next_step_;
};

}  // namespace vlpg::server::robot

#endif  // VLPG_SERVER_ROBOT_SIM_ROBOT_CLIENT_H_
