#include "core/nav/mission_types.h"

namespace vlpg {

std::string_view to_string(MissionState state) {
  switch (state) {
    case MissionState::kAccepted:
      return "accepted";
    case MissionState::kExecuting:
      return "executing";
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

}  // namespace vlpg
