#ifndef VLPG_CORE_NAV_MISSION_TYPES_H_
#define VLPG_CORE_NAV_MISSION_TYPES_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/perception/detection.h"
#include "core/search/probability_map_snapshot.h"

namespace vlpg {

// Mission states after ROS 2 actions (action_msgs/GoalStatus). The controller moves through
// accepted, executing and one of the three ends; kCanceling is a queueing service's (a cancel
// of an executing mission waits for the next control cycle).
enum class MissionState { kAccepted, kExecuting, kCanceling, kSucceeded, kCanceled, kAborted };

// Every state, in the order above: what the store, the API and the dashboard list.
inline constexpr std::array<MissionState, 6> kMissionStates = {
    MissionState::kAccepted,  MissionState::kExecuting, MissionState::kCanceling,
    MissionState::kSucceeded, MissionState::kCanceled,  MissionState::kAborted};

// What an executing mission is doing (paper Fig. 1-a).
enum class MissionPhase {
  kQuery,        // Initial viewpoint from the VLPG (Sec. III-B).
  kExplore,      // Frontier exploration with the detector (baseline 1 only).
  kNavigate,     // Theta* + local planner to the current viewpoint.
  kLook,         // At the viewpoint, waiting for a confirmed detection.
  kCenter,       // Object centering (Sec. IV-A).
  kLocalSearch,  // Not in view: probability map and the next viewpoint (Sec. IV-B).
  kSearch,       // Not in the graph: exploring where it has no views, detector on.
  kDone,
};

// Why a mission ended other than in success.
enum class MissionFailure {
  kNone,
  kNotFound,
  kUnreachable,
  kTimeout,
  kCanceled,
  kNoGraph,
  kInterrupted,  // Ended from outside: shutdown, robot disconnected.
};

// What a mission event reports. The three ends are named after their states; kAccepted and
// kCanceling are recorded by the service that queues missions, the rest by the controller.
enum class MissionEventKind {
  kAccepted,
  kPhase,        // A new phase (its message says why).
  kViewpoint,    // The initial viewpoint from the VLPG.
  kDetected,     // The object came into view.
  kReplan,       // Local search planned the next viewpoint.
  kStuck,        // No progress towards the goal.
  kUnreachable,  // No path to a viewpoint.
  kNextCluster,  // The next-ranked cluster (fallback).
  kSearchGoal,   // The search drives to the next place the graph has no views of.
  kCanceling,
  kSucceeded,
  kCanceled,
  kAborted,
};

inline constexpr std::array<MissionEventKind, 13> kMissionEventKinds = {
    MissionEventKind::kAccepted,    MissionEventKind::kPhase,       MissionEventKind::kViewpoint,
    MissionEventKind::kDetected,    MissionEventKind::kReplan,      MissionEventKind::kStuck,
    MissionEventKind::kUnreachable, MissionEventKind::kNextCluster, MissionEventKind::kSearchGoal,
    MissionEventKind::kCanceling,   MissionEventKind::kSucceeded,   MissionEventKind::kCanceled,
    MissionEventKind::kAborted};

// The names used on the API, in the store and by the dashboard ("accepted", "local_search").
std::string_view to_string(MissionState state);
std::string_view to_string(MissionPhase phase);
std::string_view to_string(MissionFailure failure);
std::string_view to_string(MissionEventKind kind);
// The inverse of to_string(); nullopt for a name that is none.
std::optional<MissionState> mission_state_named(std::string_view name);
std::optional<MissionEventKind> mission_event_kind_named(std::string_view name);

// Succeeded, canceled or aborted: the mission will not change again.
bool is_terminal(MissionState state);
// The event that ends a mission in 'terminal' (kSucceeded for kSucceeded, ...). Asserts
// is_terminal('terminal').
MissionEventKind end_event(MissionState terminal);

// The end of a mission as the controller sees it (ground truth is the evaluator's business).
struct MissionResult {
  MissionState state = MissionState::kAccepted;
  MissionFailure failure = MissionFailure::kNone;
  std::string reason;                  // Empty on success.
  Pose2 final_pose;                    // The robot's estimate, map frame.
  std::optional<Detection> detection;  // The last detection at the end, if any.
  std::vector<Pose2> viewpoints;       // Every goal driven to, in order.
  int replans = 0;                     // Local-search viewpoints planned.
  int clusters_tried = 0;              // VLPG clusters visited.
  double duration_s = 0.0;             // Robot time from start to end, s.
};

// One transition or milestone, with what a dashboard needs to draw it.
struct MissionEvent {
  std::int64_t index = 0;  // 0, 1, 2, ... within the mission.
  double stamp_s = 0.0;    // Robot time, s.
  MissionEventKind kind = MissionEventKind::kPhase;
  MissionState state = MissionState::kAccepted;
  MissionPhase phase = MissionPhase::kQuery;
  std::string message;                                    // One human-readable line.
  std::optional<Pose2> goal;                              // The viewpoint being driven to.
  std::vector<Pose2> path;                                // Its global path.
  std::optional<Detection> detection;                     // The box behind kDetected.
  std::optional<ProbabilityMapSnapshot> probability_map;  // After each map update.
  std::optional<MissionResult> result;                    // On the event that ends the mission.
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_MISSION_TYPES_H_
