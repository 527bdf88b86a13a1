#include "core/nav/object_search.h"

#include "core/nav/detection_approach.h"
#include "core/options/option_checks.h"

namespace vlpg {

ExplorationOptions ObjectSearch::exploration(const ObjectSearchOptions& options,
                                             double time_left_s) {
  OptionChecks("ObjectSearch").positive(time_left_s, "time_left_s");
  ExplorationOptions o = validated(options).exploration;
  o.max_robot_time_s = time_left_s;
  return o;
}

ObjectSearch::ObjectSearch(Robot& robot, std::span<const Pose2> graph_views, double time_left_s,
                           const ObjectSearchOptions& options)
    : robot_(robot),
      options_(options),
      explorer_(robot, {}, exploration(options, time_left_s)),
      graph_views_(graph_views.size()) {
  for (const Pose2& view : graph_views) explorer_.mark_seen(view);
}

bool ObjectSearch::tick() { return explorer_.tick(); }

Pose2 ObjectSearch::approach(const Pose2& camera_pose, const Detection& detection,
                             const CameraModel& camera) const {
  return detection_approach(robot_.occupancy(), camera_pose, detection, camera,
                            options_.approach_distance_m);
}

}  // namespace vlpg
