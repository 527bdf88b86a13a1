#ifndef VLPG_SERVER_ROBOT_ROBOT_LINK_H_
#define VLPG_SERVER_ROBOT_ROBOT_LINK_H_

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "server/robot/robot_protocol.h"

namespace vlpg::server::robot {

// The side of a robot connection the link talks to (RobotSession); thread-safe.
class RobotConnection {
 public:
  virtual ~RobotConnection() = default;
  // Queues 'message' for the robot. 'latest_only' messages (cmd_vel) replace an unsent older one.
  virtual void send(std::string message, bool latest_only) = 0;
  // Closes the connection with 'code' and 'reason' after the write in flight.
  virtual void close(std::uint16_t code, std::string reason) = 0;
};

// What the service last heard from the robot, copied out under the lock.
struct RobotSnapshot {
  std::uint64_t session = 0;  // 0: no robot connected; increases with every connection.
  std::string name;
  RobotCapabilities capabilities;
  bool sends_detections = false;  // Hello's "detections": the robot detects, not the service.
  std::optional<Odometry> odometry;
  std::uint64_t odometry_count = 0;  // Odometry messages of all sessions so far.
  std::shared_ptr<const OccupancyGrid> map;
  std::uint64_t map_version = 0;  // Increases with every map the robot sends.
  std::optional<DetectionReport> detection;
  std::shared_ptr<const Frame> frame;
  std::uint64_t frame_count = 0;
  std::optional<NavigationFeedback> navigation;
};

// For GET /api/v1/robot and /metrics.
struct RobotLinkStatus {
  bool connected = false;
  std::uint64_t session = 0;
  std::string name;
  RobotCapabilities capabilities;
  double odometry_age_s = -1.0;        // Wall time since the last odometry; -1: none this session.
  std::uint64_t connections = 0;       // Robots that said hello since the start.
  std::uint64_t rejected = 0;          // Connections refused (a robot was already connected).
  std::uint64_t messages_in = 0;       // Robot -> service messages accepted.
  std::uint64_t invalid_messages = 0;  // ... and refused with an error reply.
  std::uint64_t messages_out = 0;      // Service -> robot messages queued.
  // Odometry, frames and detection reports stamped before the last one of their kind in the
  // session: dropped (a robot clock that jumps back must reconnect).
  std::uint64_t stale_messages = 0;
  std::uint64_t undecodable_frames = 0;  // JPEG frames the service could not decode.
};

// WebSocket close code for a second robot while one is connected (4000-4999: application).
inline constexpr std::uint16_t kCloseRobotAlreadyConnected = 4009;
inline constexpr std::uint16_t kCloseProtocolError = 4002;

// The one robot the service drives over the robot link: sessions (I/O threads) feed it what the
// robot says; the mission worker reads snapshots, waits for odometry and sends commands.
class RobotLink {
 public:
  // A session whose robot said 'hello'. Returns the session number, or nullopt when another
  // robot is connected (the caller closes with kCloseRobotAlreadyConnected).
  std::optional<std::uint64_t> attach(std::shared_ptr<RobotConnection> connection,
                                      const Hello& hello);
  // The session's connection ended (no-op for one that never attached).
  void detach(const RobotConnection* connection);
  // A message (not hello) from the attached 'connection'; others are ignored. Returns false
  // when it was dropped as stale (stamped before the last one of its kind this session).
  bool receive(const RobotConnection* connection, RobotMessage message);
  void count_invalid();
  void count_undecodable_frame();

  RobotSnapshot snapshot() const;
  RobotLinkStatus status() const;
  // Waits until more than 'count' odometry messages arrived, the robot disconnects, 'deadline'
  // passes or interrupt() is called. Returns whether a newer odometry is there.
  bool wait_for_odometry(std::uint64_t count, std::chrono::steady_clock::time_point deadline);
  void interrupt();
  // Sends 'message' to the connected robot; dropped when none is connected.
  void send(const ServiceMessage& message);

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::shared_ptr<RobotConnection> connection_;
  RobotSnapshot state_;
  std::chrono::steady_clock::time_point last_odometry_wall_;
  bool interrupted_ = false;
  RobotLinkStatus counters_;
};

}  // namespace vlpg::server::robot

#endif  // VLPG_SERVER_ROBOT_ROBOT_LINK_H_
