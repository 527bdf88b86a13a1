#include "core/nav/object_search.h"

#include <cmath>

#include "core/geometry/angle.h"
#include "core/nav/detection_approach.h"
#include "core/options/option_checks.h"

namespace vlpg {

ObjectSearch::ObjectSearch(Robot& robot, std::span<const Pose2> graph_views, double time_left_s,
                           const ObjectSearchOptions& options)
    : robot_(robot),
      options_(validated(options)),
      end_s_(robot.now_s() + time_left_s),
      graph_views_(graph_views.size()),
      views_(graph_views.begin(), graph_views.end()) {
  OptionChecks("ObjectSearch").positive(time_left_s, "time_left_s");
  start_round();
}

void ObjectSearch::start_round() {
  ExplorationOptions o = options_.exploration;
  o.max_robot_time_s = std::max(end_s_ - robot_.now_s(), 1e-3);
  ExplorationCallbacks callbacks;
  callbacks.stop_on_frame = [this](const CameraFrame& frame) { return keep_view(frame); };
  explorer_.emplace(robot_, FrameEmbedding{}, o, std::move(callbacks));
  for (const Pose2& view : views_) explorer_->mark_seen(view);
  round_start_seen_ = seen_fraction();
  ++rounds_;
}

bool ObjectSearch::keep_view(const CameraFrame& frame) {
  const Pose2& p = frame.camera_pose;
  const bool moved =
      views_.size() == graph_views_ || distance(views_.back(), p) >= options_.view_spacing_m ||
      std::abs(angle_difference(views_.back().theta, p.theta)) >= options_.view_turn_rad;
  if (moved && p.is_finite()) views_.push_back(p);
  return false;  // Never stops the round: the mission stops the search on a detection.
}

bool ObjectSearch::tick() {
  if (explorer_->tick()) return true;
  const bool more =
      explorer_->result().stop == ExplorationStop::kNoReachableFrontier &&
      explorer_->result().seen_fraction - round_start_seen_ >= options_.min_round_gain &&
      robot_.now_s() < end_s_;
  if (!more) return false;
  start_round();
  return explorer_->tick();
}

Pose2 ObjectSearch::approach(const Pose2& camera_pose, const Detection& detection,
                             const CameraModel& camera) const {
  return detection_approach(robot_.occupancy(), camera_pose, detection, camera,
                            options_.approach_distance_m);
}

}  // namespace vlpg
