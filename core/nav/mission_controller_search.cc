// MissionController's search for an object its VLPG does not know: where it starts (no
// cluster, or every cluster searched), each cycle, and where it ends. Kept apart from
// mission_controller.cc so the paper's state machine reads as it did.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/geometry/pose2_format.h"
#include "core/nav/mission_controller.h"

namespace vlpg {

std::vector<Pose2> MissionController::graph_views() const {
  if (graph_views_) return graph_views_();
  std::vector<Pose2> views;
  if (context_.graph == nullptr) return views;
  views.reserve(context_.graph->size());
  for (const Node& node : context_.graph->nodes()) views.push_back(node.pose);
  return views;
}

bool MissionController::start_search(const std::string& why) {
  const double time_left = options_.max_duration_s - (robot_.now_s() - start_s_);
  if (!options_.search_unknown || time_left <= 0.0) return false;
  robot_.stop();
  consecutive_ = 0;
  search_.reset();
  goal_.reset();
  search_start_s_ = robot_.now_s();
  unknown_.emplace(robot_, graph_views(), time_left, options_.unknown_search);
  set_phase(MissionPhase::kSearch, why + "; searching for the " + object_ + " where the graph's " +
                                       std::to_string(unknown_->graph_views()) +
                                       " views did not look, detector on");
  return true;
}

void MissionController::resume_search(const std::string& why) {
  robot_.stop();
  consecutive_ = 0;
  goal_ = unknown_->goal();
  set_phase(MissionPhase::kSearch, why + "; searching on");
}

void MissionController::tick_search(const RobotObservation& seen) {
  if (confirmed() && seen.detection) {
    robot_.stop();
    const Pose2 approach = unknown_->approach(seen.camera_pose, *seen.detection, camera_);
    emit(MissionEventKind::kViewpoint,
         "the search saw the " + object_ + " after " +
             std::to_string(std::lround(robot_.now_s() - search_start_s_)) +
             " s: approach viewpoint " + to_string(approach));
    if (!drive_to(approach, "approach viewpoint")) {
      resume_search("the approach is unreachable");
    }
    return;
  }
  const std::optional<Pose2> before = unknown_->goal();
  if (!unknown_->tick()) {
    finish(MissionState::kAborted, MissionFailure::kNotFound,
           "the " + object_ + " was not found: nothing left to search (" +
               unknown_->result().reason + "); " + search_summary());
    return;
  }
  goal_ = unknown_->goal();
  if (goal_ && (!before || !(*before == *goal_))) {
    emit(MissionEventKind::kSearchGoal,
         "searching: driving to " + to_string(*goal_) + " (" +
             std::to_string(std::lround(100.0 * unknown_->seen_fraction())) +
             "% of the free space seen)");
  }
}

std::string MissionController::search_summary() const {
  return "searched " + std::to_string(std::lround(robot_.now_s() - search_start_s_)) + " s (" +
         std::to_string(unknown_->rounds()) + " round(s)) where the graph's views did not look, " +
         std::to_string(std::lround(100.0 * unknown_->seen_fraction())) +
         "% of the free space seen";
}

}  // namespace vlpg
