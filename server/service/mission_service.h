#ifndef VLPG_SERVER_SERVICE_MISSION_SERVICE_H_
#define VLPG_SERVER_SERVICE_MISSION_SERVICE_H_

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/graph/pose_graph.h"
#include "core/graph/viewpoint_query.h"
#include "db/mission_store.h"
#include "server/http/json_log.h"
#include "server/http/stream_hub.h"
#include "server/robot/robot_driver.h"
#include "server/service/exploration_bounds.h"
#include "server/service/exploration_recorder.h"
#include "server/service/exploration_run.h"
#include "server/service/frame_publisher.h"
#include "server/service/ground_truth_scorer.h"
#include "server/service/mission_event_recorder.h"
#include "server/service/mission_run.h"
#include "server/service/mission_service_options.h"
#include "server/service/view_sink.h"

namespace vlpg::server {

// A mission accepted for the queue.
struct MissionTicket {
  MissionRow row;
  std::size_t queue_position = 0;  // 0: next to run (or running).
};

// An exploration accepted for the queue.
struct ExplorationTicket {
  ExplorationRow row;
  std::size_t queue_position = 0;  // Activities ahead of it, the running one included.
};

// The robot's activities, missions and explorations, over one robot (a RobotDriver: the
// in-process simulated one or a remote one over the robot link): one at a time in one FIFO
// queue (up to queue_limit waiting), run by a worker thread once
// per control cycle (the simulator's, paced to sim_rate x real time, or the remote robot's
// odometry). It streams pose (every cycle, 10 Hz at the default period) and, through the
// FramePublisher, frames; every mission event goes through the MissionEventRecorder. A remote
// robot that disconnects aborts the running mission; missions are refused while none can run,
// and queued ones wait until one can.
class MissionService {
 public:
  // What the service borrows from the graph owner; all must stay valid until shutdown().
  struct Hooks {
    // Paper Sec. III-B on the live graph (under the owner's lock) with 'options'.
    std::function<ViewpointQueryResult(const std::string& object,
                                       const ViewpointQueryOptions& options)>
        query;
    // Where the frames seen at the node period go (embedded and offered to the VLPG); may be
    // null (no views offered).
    ViewSink* views = nullptr;
    // The camera poses of the live graph's views, for a mission's search for an object the graph
    // does not know (MissionOptions::search_unknown); may be empty (the search marks none seen).
    std::function<std::vector<Pose2>()> graph_views;
    // Runs 'work' with the file's MissionStore, serialized with every other write of the file.
    MissionEventRecorder::WithStore with_store;
    ExplorationRecorder::WithStore with_exploration_store;  // As with_store, for explorations.
    SiteId site;
  };

  // Aborts missions and explorations a previous run left unfinished ("service restarted"),
  // then starts the
  // worker on 'driver'. 'truth' scores end poses where the truth is known (null: nowhere).
  // Throws std::invalid_argument for bad options.
  MissionService(std::unique_ptr<robot::RobotDriver> driver, Hooks hooks,
                 std::shared_ptr<http::StreamHub> hub, http::JsonLog& log,
                 const MissionServiceOptions& options,
                 std::unique_ptr<const GroundTruthScorer> truth = nullptr);
  ~MissionService();
  MissionService(const MissionService&) = delete;
  MissionService& operator=(const MissionService&) = delete;

  // Extracts the object from 'text' (throws NoObjectPhrase) and queues the mission; throws
  // QueueFull when queue_limit missions already wait and RobotUnavailable when no robot can
  // take it (a remote robot is not connected or has sent no odometry).
  MissionTicket submit(const std::string& text);
  // Cancels a queued mission at once, an executing one at the next control cycle (its state is
  // "canceling" until then); an ended mission is returned unchanged. nullopt: unknown id.
  std::optional<MissionRow> cancel(std::int64_t id);
  std::optional<MissionRow> get(std::int64_t id);
  std::vector<MissionRow> list(std::optional<MissionState> state, int limit, std::int64_t before);
  std::vector<MissionEventRow> events_after(std::int64_t seq, std::optional<std::int64_t> mission,
                                            int limit);
  // The JSON text of the newest probability map of mission 'id', if it has one.
  std::optional<std::string> probability_map(std::int64_t id);
  // The JPEG bytes of the camera frame mission 'id' ended on, if it has ended and has one.
  std::optional<std::string> final_frame(std::int64_t id);
  // Missions per state in the store, every state listed (for /metrics), and the queue length.
  std::map<MissionState, int> state_counts();
  std::size_t queued() const;

  // Queues an exploration with 'bounds'; throws QueueFull, and RobotUnavailable unless
  // 'wait_for_robot' (the first start's waits queued until a robot can take it).
  ExplorationTicket explore(const ExplorationBounds& bounds, bool wait_for_robot = false);
  // As cancel() and get() for missions.
  std::optional<ExplorationRow> cancel_exploration(std::int64_t id);
  std::optional<ExplorationRow> get_exploration(std::int64_t id);
  std::vector<ExplorationRow> list_explorations(std::optional<MissionState> state, int limit,
                                                std::int64_t before);
  std::map<MissionState, int> exploration_counts();
  // Whether an exploration is queued or running (what /healthz reports).
  bool exploring() const;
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
  // One queued activity: a mission (its object) or an exploration (its bounds).
  struct Activity {
    std::int64_t id = 0;
    std::string object;
    std::optional<ExplorationBounds> exploration;
  };

  void run();
  void start_next(const Activity& activity);
  void start_mission(std::int64_t id, const std::string& object);
  void step_exploration();
  void step_active();
  void end_if_done();
  void publish_pose();
  void offer_view();

  Hooks hooks_;
  std::shared_ptr<http::StreamHub> hub_;
  http::JsonLog& log_;
  MissionServiceOptions options_;
  std::unique_ptr<robot::RobotDriver> driver_;  // Worker thread only, but for interrupt().
  std::unique_ptr<const GroundTruthScorer> truth_;
  MissionEventRecorder recorder_;
  ExplorationRecorder exploration_recorder_;
  FramePublisher frames_;  // Worker thread only.

  mutable std::mutex mutex_;  // Guards everything below.
  std::condition_variable wake_;
  std::deque<Activity> queue_;
  std::optional<std::int64_t> running_;              // The running mission.
  std::optional<std::int64_t> running_exploration_;  // Or the running exploration.
  bool cancel_running_ = false;
  bool stopping_ = false;
  std::string stop_reason_;

  std::atomic<double> sim_now_s_{0.0};         // The robot's clock, for other threads.
  std::unique_ptr<MissionRun> active_;         // Worker thread only.
  std::unique_ptr<ExplorationRun> exploring_;  // Worker thread only; never with active_.
  double next_node_s_ = 0.0;
  std::uint64_t views_session_ = 0;  // The robot connection the views' odometry chain is of.
  bool fresh_ = true;                // The last cycle brought a new robot state.
  std::thread worker_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_MISSION_SERVICE_H_
