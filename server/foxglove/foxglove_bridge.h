#ifndef VLPG_SERVER_FOXGLOVE_FOXGLOVE_BRIDGE_H_
#define VLPG_SERVER_FOXGLOVE_FOXGLOVE_BRIDGE_H_

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "core/graph/pose_graph.h"
#include "core/map/occupancy_grid.h"
#include "server/foxglove/foxglove_channel.h"
#include "server/foxglove/foxglove_scene.h"
#include "server/http/json_log.h"
#include "server/http/stream_hub.h"

namespace vlpg::server::foxglove {

class FoxgloveSession;

struct FoxgloveBridgeOptions {
  std::size_t event_queue_limit = 1024;  // Unsent events per client before close 4008, >= 1.
  std::size_t trail_poses = 600;         // Poses kept on /robot/trail, >= 2.
  double trail_spacing_m = 0.1;          // A pose joins the trail this far from the last, m, > 0.
  // /robot/trail and /vlpg/nodes are re-sent at most this often as they grow, ms (the nodes
  // at once when a mission's query colours them anew).
  std::chrono::milliseconds trail_period{500};
  std::chrono::milliseconds nodes_period{5000};
  ViewpointSceneOptions viewpoint;  // The chosen viewpoint's FOV on /vlpg/viewpoint.

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// The Foxglove endpoint's shared state (chat-multi's shared_state): a StreamHub observer that
// turns the dashboard stream's publishes into Foxglove channel messages on its own thread (so
// publishers never wait for it and it may read the graph), keeps the newest message of every
// latest-only channel for clients that subscribe later, and hands messages to the subscribed
// sessions. The occupancy map and the nodes are read through 'Hooks' when the stream says they
// changed, so the graph service stays their one source.
class FoxgloveBridge : public http::StreamObserver {
 public:
  struct Hooks {
    std::function<std::shared_ptr<const OccupancyGrid>()> map;  // The site's map.
    std::function<std::vector<Node>()> nodes;                   // Live nodes.
    // The top-k nodes of paper Sec. III-B for 'object': node id -> p(object).
    std::function<std::unordered_map<NodeId, double>(const std::string& object)> scores;
  };

  // 'log' must outlive the bridge. Throws std::invalid_argument for bad options.
  FoxgloveBridge(Hooks hooks, FoxgloveBridgeOptions options, http::JsonLog& log);
  // Stops the worker (the hooks are not called after it returns).
  ~FoxgloveBridge() override;
  FoxgloveBridge(const FoxgloveBridge&) = delete;
  FoxgloveBridge& operator=(const FoxgloveBridge&) = delete;

  const FoxgloveBridgeOptions& options() const { return options_; }
  // Distinguishes this run of the service (serverInfo.sessionId).
  const std::string& session_id() const { return session_id_; }

  // http::StreamObserver.
  void on_publish(http::StreamTopic topic, std::optional<std::uint64_t> seq,
                  const nlohmann::json& data) override;
  std::size_t clients() const override;
  void close_all() override;

  // For FoxgloveSession.
  void join(const std::shared_ptr<FoxgloveSession>& session);
  void leave(FoxgloveSession* session);
  // The newest message of latest-only 'channel', if one was made.
  std::optional<ChannelMessage> latest(Channel channel) const;

 private:
  // What the publishers handed over since the worker last looked.
  struct Inbox {
    std::optional<nlohmann::json> pose, frame, probability_map;
    std::deque<std::pair<std::uint64_t, nlohmann::json>> events;
    std::size_t events_dropped = 0;  // The oldest, when more than event_queue_limit waited.
    bool map_changed = false;
    bool graph_changed = false;
  };

  void run();
  void process(Inbox& inbox);
  void on_pose(const nlohmann::json& pose);
  void on_event(std::uint64_t seq, const nlohmann::json& event);
  void emit(Channel channel, double stamp_s, const nlohmann::json& message);

  Hooks hooks_;
  FoxgloveBridgeOptions options_;
  http::JsonLog& log_;
  std::string session_id_;

  mutable std::mutex inbox_mutex_;  // Guards inbox_ and stopping_.
  std::condition_variable wake_;
  Inbox inbox_;
  bool stopping_ = false;

  mutable std::mutex sessions_mutex_;  // Guards sessions_ and latest_.
  std::unordered_map<FoxgloveSession*, std::weak_ptr<FoxgloveSession>> sessions_;
  std::array<std::optional<ChannelMessage>, kChannelCount> latest_;
  std::atomic<std::size_t> clients_{0};

  // Worker thread only.
  double now_s_ = 0.0;  // The newest robot stamp seen.
  std::shared_ptr<const OccupancyGrid> map_;
  std::deque<Pose2> trail_;
  bool trail_dirty_ = false;
  bool nodes_dirty_ = true;
  bool nodes_rescored_ = false;  // Sent regardless of nodes_period.
  std::optional<Pose2> goal_;
  std::unordered_map<std::int64_t, std::string> objects_;  // Mission id -> object, from "accepted".
  std::optional<std::int64_t> scored_mission_;
  std::string scored_object_;
  std::unordered_map<NodeId, double> scores_;
  std::chrono::steady_clock::time_point next_trail_, next_nodes_;

  std::thread worker_;  // Last: started once everything above is built.
};

}  // namespace vlpg::server::foxglove

#endif  // VLPG_SERVER_FOXGLOVE_FOXGLOVE_BRIDGE_H_
