#ifndef VLPG_SERVER_ROBOT_ROS2_ROS2_LINK_H_
#define VLPG_SERVER_ROBOT_ROS2_ROS2_LINK_H_

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/nav/robot.h"
#include "server/http/json_log.h"
#include "server/robot/ros2/foxglove_client.h"
#include "server/robot/ros2/ros2_options.h"
#include "server/robot/ros2/ros2_state.h"

namespace vlpg::server::robot::ros2 {

// One topic the service reads, for GET /api/v1/robot.
struct TopicStatus {
  std::string role;   // "odometry", "tf", "tf_static", "map", "camera", "camera_info", ...
  std::string topic;  // "/odom".
  std::vector<std::string> types;  // The schemas accepted ("nav_msgs/msg/Odometry").
  bool required = true;
  // "waiting" (not advertised yet), "subscribed", "missing" (not advertised topic_grace_s
  // after connecting, or unadvertised), "wrong_schema" (advertised as another type).
  std::string state = "waiting";
  std::string advertised_type;
  std::uint64_t messages = 0;
  std::uint64_t invalid = 0;  // Payloads that did not decode as their type.
  std::uint64_t bytes = 0;
};

struct Ros2LinkStatus {
  std::string url;
  bool connected = false;
  std::string server_name;
  std::uint64_t session = 0;
  std::uint64_t connections = 0;
  double odometry_age_s = -1.0;  // Wall time since the last odometry; -1: none this session.
  RobotCapabilities capabilities;
  std::string cmd_vel_type;  // What cmd_vel is published as.
  std::vector<TopicStatus> topics;
  std::uint64_t messages_out = 0;
  std::uint64_t bytes_out = 0;
  std::uint64_t bytes_in = 0;
};

// The ROS 2 robot behind foxglove_bridge: a FoxgloveClient on its own I/O thread subscribes to
// the configured topics as they are advertised (refusing other schemas), decodes what arrives
// into a Ros2State, and publishes commands with clientPublish. Only the newest message of each
// topic is kept. Thread-safe; the mission worker reads snapshots and waits for odometry.
class Ros2Link final : private FoxgloveClientListener {
 public:
  // Throws std::invalid_argument for invalid 'options'. 'log' must outlive this.
  Ros2Link(Ros2Options options, http::JsonLog& log);
  ~Ros2Link() override;

  void start();  // Connects (and keeps reconnecting) on the link's thread.

  Ros2Snapshot snapshot() const;
  Ros2LinkStatus status() const;
  RobotCapabilities capabilities() const;
  // Why a mission cannot run on what the robot sends now, or nullopt.
  std::optional<std::string> problem() const;
  // As RobotLink::wait_for_odometry.
  bool wait_for_odometry(std::uint64_t count, std::chrono::steady_clock::time_point deadline);
  void interrupt();

  void publish_velocity(const UnicycleCommand& command);
  void publish_goal(const Pose2& goal);
  void publish_detection_target(const std::string& object);

 private:
  enum class Output { kCmdVel = 1, kGoal = 2, kDetectionTarget = 3 };  // Client channel ids.

  // FoxgloveClientListener (the I/O thread).
  void on_connected(const ServerInfo& info) override;
  void on_advertise(const Advertise& advertise) override;
  void on_unadvertise(const Unadvertise& unadvertise) override;
  void on_status(const ServerStatus& status) override;
  void on_message(const MessageData& message) override;
  void on_disconnected(const std::string& why) override;

  void add_input(const std::string& role, const std::string& topic, std::vector<std::string> types,
                 bool required);
  void decode_into_state(std::size_t input, std::string_view payload);
  void report_missing(std::uint64_t session);
  void publish(Output output, const char* type, std::string payload);
  std::string cmd_vel_type_locked() const;
  bool advertises(const std::string& topic) const;  // Under the lock.
  RobotCapabilities capabilities_locked() const;

  Ros2Options options_;
  http::JsonLog& log_;
  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  FoxgloveClient client_;
  boost::asio::steady_timer grace_timer_;
  std::thread thread_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  Ros2State state_;
  std::vector<TopicStatus> inputs_;
  std::vector<std::uint32_t> channel_of_input_;      // 0: none.
  std::map<std::uint32_t, ServerChannel> channels_;  // What the bridge advertises, by id.
  ServerInfo server_;
  bool connected_ = false;
  bool grace_over_ = false;  // topic_grace_s passed since this session's serverInfo.
  std::uint64_t session_ = 0;
  std::map<std::uint32_t, std::string> client_advertised_;  // Channel -> type, this session.
  std::chrono::steady_clock::time_point last_odometry_wall_;
  bool interrupted_ = false;
  std::uint64_t messages_out_ = 0;
  std::uint64_t bytes_out_ = 0;
  std::uint64_t bytes_in_ = 0;
};

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_ROS2_LINK_H_
