#include "core/nav/mission_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/geometry/angle.h"
#include "core/geometry/pose2_format.h"
#include "core/options/option_checks.h"
#include "core/perception/query_prompt.h"
#include "core/planning/centering/bbox_depth.h"
#include "core/planning/local/progress_to_goal.h"
#include "core/search/probability_map_snapshot.h"

namespace vlpg {
namespace {

// Where the local window of a cluster is centred: half the camera range in front of its best
// viewpoint, where the cluster's views overlap (the object is in front of them, not at them).
Pose2 search_centre(const Pose2& viewpoint, double range_m) {
  return {viewpoint.x + 0.5 * range_m * std::cos(viewpoint.theta),
          viewpoint.y + 0.5 * range_m * std::sin(viewpoint.theta), 0.0};
}

}  // namespace

MissionController::MissionController(MissionContext context, Robot& robot,
                                     std::string object_phrase, const MissionOptions& options,
                                     EventSink sink, GraphViews graph_views)
    : context_(context),
      robot_(robot),
      object_(std::move(object_phrase)),
      options_(validated(options)),
      sink_(std::move(sink)),
      graph_views_(std::move(graph_views)),
      camera_(options.camera),
      navigator_(robot, options_.navigation) {
  if (object_.empty()) throw std::invalid_argument("MissionController: empty object phrase");
  start_s_ = robot_.now_s();
}

bool MissionController::done() const { return is_terminal(result_.state); }

void MissionController::start() {
  result_.state = MissionState::kExecuting;
  set_phase(MissionPhase::kQuery, "querying the VLPG for \"" + object_ + "\"");
  if (context_.graph == nullptr || context_.encoder == nullptr || context_.prior_map == nullptr ||
      context_.graph->size() == 0) {
    finish(MissionState::kAborted, MissionFailure::kNoGraph, "no visual-language pose graph");
    return;
  }
  ViewpointQuery query(*context_.prior_map, options_.query);
  const std::vector<float> prompt = context_.encoder->encode_text(object_prompt(object_));
  const std::vector<float> other = context_.encoder->encode_text(other_prompt());
  ViewpointQueryResult r = query.run(*context_.graph, {context_.encoder->id(), prompt, other});
  if (r.clusters.empty()) {
    const std::string why = "\"" + object_ + "\" not found in the graph";
    if (!start_search(why)) finish(MissionState::kAborted, MissionFailure::kNotFound, why);
    return;
  }
  begin(std::move(r.clusters));
}

void MissionController::start_with_clusters(std::vector<ViewpointCluster> clusters) {
  result_.state = MissionState::kExecuting;
  set_phase(MissionPhase::kQuery, "querying the VLPG for \"" + object_ + "\"");
  if (clusters.empty()) {
    const std::string why = "\"" + object_ + "\" not found in the graph";
    if (!start_search(why)) finish(MissionState::kAborted, MissionFailure::kNotFound, why);
    return;
  }
  begin(std::move(clusters));
}

void MissionController::start_with_viewpoint(const Pose2& viewpoint) {
  result_.state = MissionState::kExecuting;
  ViewpointCluster only;
  only.best.pose = viewpoint;
  only.members.push_back(only.best);
  only.confidence = 1.0;
  begin({only});
}

void MissionController::begin(std::vector<ViewpointCluster> clusters) {
  clusters_ = std::move(clusters);
  cluster_ = 0;
  result_.clusters_tried = 1;
  const ViewpointCluster& c = clusters_.front();
  emit(MissionEventKind::kViewpoint, "initial viewpoint " + to_string(c.best.pose) +
                                         " from a cluster of " + std::to_string(c.members.size()) +
                                         " views");
  if (!drive_to(c.best.pose, "initial viewpoint")) handle_miss(robot_.state().pose);
}

bool MissionController::tick() {
  if (done()) return false;
  if (robot_.now_s() - start_s_ >= options_.max_duration_s) {
    finish(MissionState::kAborted, MissionFailure::kTimeout,
           "not found within " + std::to_string(static_cast<int>(options_.max_duration_s)) + " s" +
               (unknown_ ? "; " + search_summary() : ""));
    return false;
  }
  const UnicycleState state = robot_.state();
  const RobotObservation seen = robot_.observe(object_);
  const bool strong = seen.detection && seen.detection->score >= options_.min_detection_score;
  // Detections confirm per camera frame, not per control cycle: a robot whose detector runs
  // slower than the controller reports one frame's box for several cycles.
  if (!counted_stamp_s_ || seen.stamp_s > *counted_stamp_s_) {
    consecutive_ = strong ? consecutive_ + 1 : 0;
    counted_stamp_s_ = seen.stamp_s;
  }
  if (strong) {
    if (!last_detection_) emit(MissionEventKind::kDetected, "the " + object_ + " is in view");
    last_detection_ = seen.detection;
    last_seen_s_ = seen.stamp_s;
  } else if (last_detection_ && seen.stamp_s - last_seen_s_ > options_.lost_timeout_s) {
    last_detection_.reset();
  }
  switch (phase_) {
    case MissionPhase::kNavigate:
      tick_navigate(state);
      break;
    case MissionPhase::kLook:
      tick_look(seen);
      break;
    case MissionPhase::kCenter:
      tick_center(state, seen);
      break;
    case MissionPhase::kSearch:
      tick_search(seen);
      break;
    default:
      break;
  }
  return !done();
}

void MissionController::tick_navigate(const UnicycleState& state) {
  if (options_.centering && confirmed() && robot_.capabilities().cmd_vel &&
      distance(state.pose, *goal_) <= options_.centering_engage_m) {
    enter_center();
    return;
  }
  const GoalNavigatorStep step = navigator_.tick(state);
  if (step.stuck_replanned) {
    emit(MissionEventKind::kStuck,
         "no progress towards " + to_string(*goal_) + "; planned a new path");
  }
  if (step.status == GoalStatus::kReached) {
    enter_look();
  } else if (step.status == GoalStatus::kFailed) {
    if (navigator_.failure() != GoalFailure::kRobotFailed) {
      emit(MissionEventKind::kStuck, navigator_.failure_reason() + "; giving the viewpoint up");
    }
    handle_miss(state.pose);
  }
}

void MissionController::enter_look() {
  robot_.stop();
  set_phase(MissionPhase::kLook, "at the viewpoint, looking for the " + object_);
}

void MissionController::tick_look(const RobotObservation& seen) {
  robot_.stop();
  if (confirmed()) {
    if (options_.centering && robot_.capabilities().cmd_vel) {
      enter_center();
    } else {
      finish(MissionState::kSucceeded, MissionFailure::kNone, "");
    }
    return;
  }
  if (seen.stamp_s - phase_start_s_ >= options_.look_dwell_s) handle_miss(seen.camera_pose);
}

void MissionController::enter_center() {
  if (!centering_) centering_.emplace(options_.centering_term, camera_);
  if (!center_planner_) center_planner_.emplace(options_.navigation.follower.planner);
  center_planner_->reset();
  settled_ = 0;
  set_phase(MissionPhase::kCenter, "centering the " + object_ + " in the camera view");
}

void MissionController::tick_center(const UnicycleState& state, const RobotObservation& seen) {
  const double now = seen.stamp_s;
  if (!last_detection_) {
    enter_look();
    return;
  }
  const bool fresh = seen.detection && seen.detection->score >= options_.min_detection_score;
  const double half_width = 0.5 * camera_.options().image_width;
  if (fresh) {
    const double u = std::clamp(box_centre_u(*seen.detection), 0.0, 2.0 * half_width);
    const std::optional<double> range =
        bbox_range(robot_.occupancy(), seen.camera_pose, u, camera_);
    centering_->set_observation(seen.camera_pose, u, range.value_or(camera_.options().max_range_m));
  }
  const bool centred =
      fresh && std::abs(box_centre_u(*seen.detection) - half_width) < options_.centred_px;
  const bool at_rest = std::abs(state.v_mps) < options_.settle_speed_mps &&
                       std::abs(state.w_radps) < options_.settle_turn_radps;
  settled_ = centred && at_rest ? settled_ + 1 : 0;
  if (settled_ >= options_.settle_cycles ||
      (now - phase_start_s_ >= options_.center_timeout_s && fresh)) {
    finish(MissionState::kSucceeded, MissionFailure::kNone, "");
    return;
  }
  navigator_.refresh_maps(false);
  // The progress goal is the robot's own position facing the object: centering and zoom
  // (eqs. 5-7) decide the motion, the progress term only keeps it from wandering.
  const double bearing = camera_.bearing_of_column(box_centre_u(*last_detection_));
  const Pose2 hold{state.pose.x, state.pose.y, wrap_angle(state.pose.theta + bearing)};
  const ProgressToGoal progress({hold}, options_.navigation.follower.progress);
  const std::vector<const ProgressTerm*> terms{&*centering_};
  const LocalPlannerResult plan = center_planner_->plan(state, navigator_.field(), progress, terms);
  robot_.command_velocity(plan.command);
}

void MissionController::handle_miss(const Pose2& pose_seen) {
  robot_.stop();
  consecutive_ = 0;
  if (unknown_) {
    resume_search("the " + object_ + " was not confirmed at the approach");
    return;
  }
  if (options_.local_search) {
    if (!search_) {
      const ViewpointCluster& c = clusters_[cluster_];
      std::vector<Pose2> views;
      for (const ScoredNode& n : c.members) views.push_back(n.pose);
      search_.emplace(robot_.occupancy(),
                      search_centre(c.best.pose, options_.search.fov.max_range_m), views,
                      options_.search);
    }
    search_->report_miss(pose_seen);
    phase_ = MissionPhase::kLocalSearch;
    while (true) {
      const std::optional<Pose2> next = search_->plan_next(robot_.state().pose);
      if (!next) break;
      ++result_.replans;
      emit(MissionEventKind::kReplan,
           "not in view; local search viewpoint " + std::to_string(search_->replans()) + " of " +
               std::to_string(options_.search.max_replans) + " at " + to_string(*next));
      if (drive_to(*next, "local search")) return;
      search_->report_miss(*next);
    }
  }
  if (try_next_cluster()) return;
  const std::string why = "the " + object_ + " was not found at " +
                          std::to_string(result_.viewpoints.size()) + " viewpoint(s)";
  if (!start_search(why)) finish(MissionState::kAborted, MissionFailure::kNotFound, why);
}

bool MissionController::try_next_cluster() {
  if (!options_.next_cluster_fallback) return false;
  while (cluster_ + 1 < clusters_.size() && result_.clusters_tried < options_.max_clusters) {
    ++cluster_;
    ++result_.clusters_tried;
    search_.reset();
    emit(MissionEventKind::kNextCluster, "trying cluster " + std::to_string(cluster_ + 1) + " of " +
                                             std::to_string(clusters_.size()));
    if (drive_to(clusters_[cluster_].best.pose, "next cluster")) return true;
  }
  return false;
}

bool MissionController::drive_to(const Pose2& goal, const std::string& why) {
  result_.viewpoints.push_back(goal);
  goal_ = goal;
  if (!navigator_.start(goal)) {
    emit(MissionEventKind::kUnreachable,
         why + " " + to_string(goal) + " is unreachable: " + navigator_.failure_reason());
    return false;
  }
  set_phase(MissionPhase::kNavigate, "driving to the " + why + " " + to_string(goal));
  return true;
}

void MissionController::cancel(const std::string& reason) {
  if (done()) return;
  finish(MissionState::kCanceled, MissionFailure::kCanceled, reason);
}

void MissionController::abort(const std::string& reason) {
  if (done()) return;
  finish(MissionState::kAborted, MissionFailure::kInterrupted, reason);
}

void MissionController::finish(MissionState state, MissionFailure failure,
                               const std::string& reason) {
  robot_.stop();
  result_.state = state;
  result_.failure = failure;
  result_.reason = reason;
  result_.final_pose = robot_.state().pose;
  result_.detection = last_detection_;
  result_.duration_s = robot_.now_s() - start_s_;
  phase_ = MissionPhase::kDone;
  emit(end_event(state),
       state == MissionState::kSucceeded ? "the " + object_ + " is in view and centred" : reason);
}

void MissionController::set_phase(MissionPhase phase, const std::string& message) {
  phase_ = phase;
  phase_start_s_ = robot_.now_s();
  emit(MissionEventKind::kPhase, message);
}

void MissionController::emit(MissionEventKind kind, const std::string& message) {
  if (!sink_) {
    ++events_;
    return;
  }
  MissionEvent event;
  event.index = events_++;
  event.stamp_s = robot_.now_s();
  event.kind = kind;
  event.state = result_.state;
  event.phase = phase_;
  event.message = message;
  event.goal = goal_;
  if (kind == MissionEventKind::kPhase && phase_ == MissionPhase::kNavigate) {
    event.path = navigator_.path();
  } else if (unknown_ && phase_ == MissionPhase::kSearch) {
    event.path = unknown_->path();
  }
  if (kind == MissionEventKind::kDetected) event.detection = last_detection_;
  if (search_ && (kind == MissionEventKind::kReplan || kind == MissionEventKind::kAborted)) {
    event.probability_map = snapshot_of(search_->probability_map(), search_->window());
  }
  if (done()) event.result = result_;
  sink_(event);
}

}  // namespace vlpg
