#ifndef VLPG_CORE_NAV_MISSION_TYPES_H_
#define VLPG_CORE_NAV_MISSION_TYPES_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/perception/detection.h"
#include "core/search/probability_map_snapshot.h"

namespace vlpg {

// Mission states after ROS 2 actions (accepted, executing, succeeded, canceled, aborted).
enum class MissionState { kAccepted, kExecuting, kSucceeded, kCanceled, kAborted };

// What an executing mission is doing (paper Fig. 1-a).
enum class MissionPhase {
  kQuery,        // Initial viewpoint from the VLPG (Sec. III-B).
  kExplore,      // Frontier exploration with the detector (baseline 1 only).
  kNavigate,     // Theta* + local planner to the current viewpoint.
  kLook,         // At the viewpoint, waiting for a confirmed detection.
  kCenter,       // Object centering (Sec. IV-A).
  kLocalSearch,  // Not in view: probability map and the next viewpoint (Sec. IV-B).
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

std::string_view to_string(MissionState state);
std::string_view to_string(MissionPhase phase);
std::string_view to_string(MissionFailure failure);

// One transition or milestone, with what a dashboard needs to draw it.
struct MissionEvent {
  std::int64_t index = 0;  // 0, 1, 2, ... within the mission.
  double stamp_s = 0.0;    // Robot time, s.
  std::string type;        // "accepted", "phase", "goal", "detected", "lost", "replan", ...
  MissionState state = MissionState::kAccepted;
  MissionPhase phase = MissionPhase::kQuery;
  std::string message;                                    // One human-readable line.
  std::optional<Pose2> goal;                              // The viewpoint being driven to.
  std::vector<Pose2> path;                                // Its global path.
  std::optional<Detection> detection;                     // The box behind "detected".
  std::optional<ProbabilityMapSnapshot> probability_map;  // After each map update.
};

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

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_MISSION_TYPES_H_
