#include "core/nav/mission_types.h"

#include <cassert>

namespace vlpg {
namespace {

// The inverse of to_string() over 'all'.
template <typename T, std::size_t N>
std::optional<T> named(const std::array<T, N>& all, std::string_view name) {
  for (const T value : all) {
    if (to_string(value) == name) return value;
  }
  return std::nullopt;
}

}  // namespace

std::string_view to_string(MissionState state) {
  switch (state) {
    case MissionState::kAccepted:
      return "accepted";
    case MissionState::kExecuting:
      return "executing";
    case MissionState::kCanceling:
      return "canceling";
    case MissionState::kSucceeded:
      return "succeeded";
    case MissionState::kCanceled:
      return "canceled";
    case MissionState::kAborted:
      return "aborted";
  }
  return "unknown";
}

std::string_view to_string(MissionPhase phase) {
  switch (phase) {
    case MissionPhase::kQuery:
      return "query";
    case MissionPhase::kExplore:
      return "explore";
    case MissionPhase::kNavigate:
      return "navigate";
    case MissionPhase::kLook:
      return "look";
    case MissionPhase::kCenter:
      return "center";
    case MissionPhase::kLocalSearch:
      return "local_search";
    case MissionPhase::kSearch:
      return "search";
    case MissionPhase::kDone:
      return "done";
  }
  return "unknown";
}

std::string_view to_string(MissionFailure failure) {
  switch (failure) {
    case MissionFailure::kNone:
      return "none";
    case MissionFailure::kNotFound:
      return "not_found";
    case MissionFailure::kUnreachable:
      return "unreachable";
    case MissionFailure::kTimeout:
      return "timeout";
    case MissionFailure::kCanceled:
      return "canceled";
    case MissionFailure::kNoGraph:
      return "no_graph";
    case MissionFailure::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

std::string_view to_string(MissionEventKind kind) {
  switch (kind) {
    case MissionEventKind::kAccepted:
      return "accepted";
    case MissionEventKind::kPhase:
      return "phase";
    case MissionEventKind::kViewpoint:
      return "viewpoint";
    case MissionEventKind::kDetected:
      return "detected";
    case MissionEventKind::kReplan:
      return "replan";
    case MissionEventKind::kStuck:
      return "stuck";
    case MissionEventKind::kUnreachable:
      return "unreachable";
    case MissionEventKind::kNextCluster:
      return "next_cluster";
    case MissionEventKind::kSearchGoal:
      return "search_goal";
    case MissionEventKind::kCanceling:
      return "canceling";
    case MissionEventKind::kSucceeded:
      return "succeeded";
    case MissionEventKind::kCanceled:
      return "canceled";
    case MissionEventKind::kAborted:
      return "aborted";
  }
  return "unknown";
}

std::optional<MissionState> mission_state_named(std::string_view name) {
  return named(kMissionStates, name);
}

std::optional<MissionEventKind> mission_event_kind_named(std::string_view name) {
  return named(kMissionEventKinds, name);
}

bool is_terminal(MissionState state) {
  return state == MissionState::kSucceeded || state == MissionState::kCanceled ||
         state == MissionState::kAborted;
}

MissionEventKind end_event(MissionState terminal) {
  assert(is_terminal(terminal));
  if (terminal == MissionState::kSucceeded) return MissionEventKind::kSucceeded;
  return terminal == MissionState::kCanceled ? MissionEventKind::kCanceled
                                             : MissionEventKind::kAborted;
}

}  // namespace vlpg
