#ifndef VLPG_SERVER_SERVICE_MISSION_SERVICE_H_
#define VLPG_SERVER_SERVICE_MISSION_SERVICE_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/graph/pose_graph.h"
#include "core/graph/viewpoint_query.h"
#include "core/nav/mission_options.h"
#include "core/nav/mission_types.h"
#include "core/sim/column_camera.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/simulated_robot.h"
#include "core/sim/world.h"
#include "db/mission_store.h"
#include "server/http/json_log.h"
#include "server/http/stream_hub.h"
#include "server/robot/robot_driver.h"
#include "server/robot/robot_link.h"

namespace vlpg::server {

struct MissionServiceOptions {
  double sim_rate = 1.0;        // Simulated seconds per wall second, > 0 (1: real time).
  std::size_t queue_limit = 4;  // Missions that may wait behind the active one; more: 409.
  double frame_period_s = 0.2;  // Camera frames are streamed this often, robot time, s, > 0.
  double node_period_s = 1.0;   // Views offered to the VLPG while a mission runs, s; 0: off.
  int jpeg_quality = 70;        // Of the streamed frames, 1..100.
  Pose2 start{1.5, 6.2, 0.0};   // Where the simulated robot starts (the default world's start).
  MissionOptions mission;       // The controller (VLPG-Nav with the next-cluster fallback).
  SimulatedRobotOptions robot;  // The simulated robot, camera and detector.

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// A mission accepted for the queue.
struct MissionTicket {
  MissionRow row;
  std::size_t queue_position = 0;  // 0: next to run (or running).
};

// Missions over one robot, the in-process simulated one or a remote one over the robot link:
// one at a time, the rest queued (up to queue_limit), run by a worker thread once per control
// cycle (the simulator's, paced to sim_rate x real time, or the remote robot's odometry). It
// streams pose (every cycle, 10 Hz at the default period), frames and probability maps, and
// stores every mission event before streaming it with its seq. A remote robot that disconnects
// aborts the running mission; missions are refused while none is connected.
class MissionService {
 public:
  // What the service borrows from the graph owner; all must stay valid until shutdown().
  struct Hooks {
    // Paper Sec. III-B on the live graph (under the owner's lock).
    std::function<ViewpointQueryResult(const std::string& object)> query;
    // Offers a view to the VLPG (novelty rule and persistence are the owner's); may be empty.
    std::function<void(const NodeInput& input)> offer_node;
    // Runs 'work' with the file's MissionStore, serialized with every other write of the file.
    std::function<void(const std::function<void(MissionStore&)>& work)> with_store;
    SiteId site;
  };

  // Aborts missions a previous run left unfinished ("service restarted"), then starts the
  // worker. 'remote': the robot link to drive (must outlive this); null: the in-process
  // simulated robot in 'world'. Throws std::invalid_argument for bad options.
  MissionService(World world, Hooks hooks, std::shared_ptr<http::StreamHub> hub, http::JsonLog& log,
                 const MissionServiceOptions& options, robot::RobotLink* remote = nullptr);
  ~MissionService();
  MissionService(const MissionService&) = delete;
  MissionService& operator=(const MissionService&) = delete;

  // Extracts the object from 'text' (throws NoObjectPhrase) and queues the mission; throws
  // QueueFull when queue_limit missions already wait and RobotUnavailable when no robot can
  // take it (a remote robot is not connected).
  MissionTicket submit(const std::string& text);
  // Cancels a queued mission at once, an executing one at the next control cycle (its state is
  // "canceling" until then); an ended mission is returned unchanged. nullopt: unknown id.
  std::optional<MissionRow> cancel(std::int64_t id);
  std::optional<MissionRow> get(std::int64_t id);
  std::vector<MissionRow> list(std::optional<std::string> state, int limit, std::int64_t before);
  std::vector<MissionEventRow> events_after(std::int64_t seq, std::optional<std::int64_t> mission,
                                            int limit);
  // The newest probability map of mission 'id' (from its stored events), if it has one.
  std::optional<nlohmann::json> probability_map(std::int64_t id);
  // Missions per state in the store (for /metrics), and the queue length.
  std::map<std::string, int> state_counts();
  std::size_t queued() const;
  // Stops the worker; the active and queued missions are aborted with 'reason'. Idempotent.
  void shutdown(const std::string& reason);

  class QueueFull : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
  };
  class RobotUnavailable : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
  };
  const char* robot_mode() const { return driver_->mode(); }

 private:
  struct Active;
  void run();
  void start_next(std::int64_t id, const std::string& object);
  void step_active();
  void publish_pose();
  void publish_frame();
  void offer_view(double now);
  void record(std::int64_t mission, const MissionEvent& event);
  nlohmann::json result_json(const MissionResult& result);

  World world_;
  Hooks hooks_;
  std::shared_ptr<http::StreamHub> hub_;
  http::JsonLog& log_;
  MissionServiceOptions options_;
  SimEncoder encoder_;
  ColumnCamera truth_camera_;                   // Scores end poses where the truth is known.
  std::unique_ptr<robot::RobotDriver> driver_;  // Worker thread only, but for interrupt().

  mutable std::mutex mutex_;  // Guards everything below.
  std::condition_variable wake_;
  std::deque<std::pair<std::int64_t, std::string>> queue_;  // (id, object).
  std::optional<std::int64_t> running_;
  bool cancel_running_ = false;
  bool stopping_ = false;
  std::string stop_reason_;

  std::atomic<double> sim_now_s_{0.0};  // The robot's clock, for other threads.
  std::unique_ptr<Active> active_;      // Worker thread only.
  double next_frame_s_ = 0.0;
  double next_node_s_ = 0.0;
  std::uint64_t node_seed_ = 0;
  bool fresh_ = true;  // The last cycle brought a new robot state.
  std::thread worker_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_MISSION_SERVICE_H_
