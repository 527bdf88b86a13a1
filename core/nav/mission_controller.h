#ifndef VLPG_CORE_NAV_MISSION_CONTROLLER_H_
#define VLPG_CORE_NAV_MISSION_CONTROLLER_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/camera_model.h"
#include "core/graph/pose_graph.h"
#include "core/graph/viewpoint_query.h"
#include "core/nav/goal_navigator.h"
#include "core/nav/mission_options.h"
#include "core/nav/mission_types.h"
#include "core/nav/object_search.h"
#include "core/nav/robot.h"
#include "core/perception/encoder.h"
#include "core/planning/centering/object_centering.h"
#include "core/planning/local/local_planner.h"
#include "core/search/local_search.h"

namespace vlpg {

// What start() reads to query the VLPG itself; start_with_clusters() and start_with_viewpoint()
// read none of it. Not owned; all must outlive the controller.
struct MissionContext {
  const PoseGraph* graph = nullptr;          // The VLPG.
  const OccupancyGrid* prior_map = nullptr;  // The map the VLPG's FOVs are clipped by.
  const Encoder* encoder = nullptr;          // The graph's encoder, for the two prompts.
};

// The mission state machine over a Robot (paper Fig. 1-a): initial viewpoint from the VLPG,
// navigate (GoalNavigator: Theta* + MPEPC local planner, arriving at the heading), detect, centre;
// or, not in view, local search and navigate again; optionally the next-ranked cluster; optionally,
// when the graph does not know the object, a search where it has no views (ObjectSearch) and
// the approach to what the detector saw; success, or aborted with a reason. Driven by tick() once
// per control period from one thread; every transition is a MissionEvent, the first one when
// start*() is called (accepting a mission is the caller's: a service accepts and queues it before a
// controller exists), the last one carrying the result.
class MissionController {
 public:
  using EventSink = std::function<void(const MissionEvent&)>;
  // The camera poses of the graph's views, read when a search for an object the graph does not
  // know starts (MissionOptions::search_unknown): a service reads its live graph under its own
  // lock. Empty: the poses of the context's graph's nodes, if there is a graph.
  using GraphViews = std::function<std::vector<Pose2>()>;

  // Throws std::invalid_argument for bad 'options' or an empty 'object_phrase'.
  MissionController(MissionContext context, Robot& robot, std::string object_phrase,
                    const MissionOptions& options, EventSink sink = {},
                    GraphViews graph_views = {});

  // Queries the VLPG and drives to the largest cluster's best viewpoint (or aborts: no graph,
  // nothing matched, unreachable). Throws GraphError when the encoder and graph disagree.
  void start();
  // Skips the VLPG: drives to 'viewpoint' as the only candidate (e.g. a detection's approach).
  void start_with_viewpoint(const Pose2& viewpoint);
  // Uses 'clusters' from a query made elsewhere (e.g. a service holding the graph under its own
  // lock), largest first; aborts as start() does when there are none.
  void start_with_clusters(std::vector<ViewpointCluster> clusters);
  // One control cycle: observe, decide, command the robot. Returns false once the mission ended.
  bool tick();
  // Stops the robot and ends the mission as canceled with 'reason'; no-op once it has ended.
  void cancel(const std::string& reason);
  // Stops the robot and ends the mission as aborted (kInterrupted) with 'reason', e.g. on
  // shutdown or when the robot link drops; no-op once it has ended.
  void abort(const std::string& reason);

  MissionState state() const { return result_.state; }
  MissionPhase phase() const { return phase_; }
  bool done() const;
  const MissionResult& result() const { return result_; }
  const std::string& object_phrase() const { return object_; }
  const std::vector<ViewpointCluster>& clusters() const { return clusters_; }
  // The last confirmed-strength detection, until lost_timeout_s passes without one.
  const std::optional<Detection>& last_detection() const { return last_detection_; }
  // The viewpoint being driven to, if any.
  const std::optional<Pose2>& goal() const { return goal_; }
  // The current local search's probability map, if one is running.
  const LocalSearch* local_search() const { return search_ ? &*search_ : nullptr; }
  // The search for an object the graph does not know, once it started.
  const ObjectSearch* unknown_search() const { return unknown_ ? &*unknown_ : nullptr; }

 private:
  void begin(std::vector<ViewpointCluster> clusters);
  void tick_navigate(const UnicycleState& state);
  void tick_look(const RobotObservation& seen);
  void tick_center(const UnicycleState& state, const RobotObservation& seen);
  void enter_look();
  void enter_center();
  void handle_miss(const Pose2& pose_seen);
  bool try_next_cluster();
  bool start_search(const std::string& why);
  void resume_search(const std::string& why);
  void tick_search(const RobotObservation& seen);
  std::vector<Pose2> graph_views() const;
  std::string search_summary() const;
  bool drive_to(const Pose2& goal, const std::string& why);
  bool confirmed() const { return consecutive_ >= options_.confirm_detections; }
  void finish(MissionState state, MissionFailure failure, const std::string& reason);
  void emit(MissionEventKind kind, const std::string& message);
  void set_phase(MissionPhase phase, const std::string& message);

  MissionContext context_;
  Robot& robot_;
  std::string object_;
  MissionOptions options_;
  EventSink sink_;
  GraphViews graph_views_;
  CameraModel camera_;

  MissionPhase phase_ = MissionPhase::kQuery;
  MissionResult result_;
  std::int64_t events_ = 0;
  double start_s_ = 0.0;
  std::vector<ViewpointCluster> clusters_;
  std::size_t cluster_ = 0;

  GoalNavigator navigator_;
  std::optional<Pose2> goal_;

  int consecutive_ = 0;
  std::optional<double> counted_stamp_s_;  // Stamp of the last frame counted in consecutive_.
  std::optional<Detection> last_detection_;
  double phase_start_s_ = 0.0;
  double last_seen_s_ = 0.0;
  int settled_ = 0;
  std::optional<ObjectCenteringTerm> centering_;
  std::optional<LocalPlanner> center_planner_;
  std::optional<LocalSearch> search_;
  std::optional<ObjectSearch> unknown_;
  double search_start_s_ = 0.0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_MISSION_CONTROLLER_H_
