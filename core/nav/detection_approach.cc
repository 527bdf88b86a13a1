#include "core/nav/detection_approach.h"

#include <algorithm>
#include <cmath>

#include "core/planning/centering/bbox_depth.h"

namespace vlpg {

Pose2 detection_approach(const OccupancyGrid& map, const Pose2& camera_pose,
                         const Detection& detection, const CameraModel& camera,
                         double approach_distance_m) {
  const double u = box_centre_u(detection);
  const double bearing = camera_pose.theta + camera.bearing_of_column(u);
  const double range =
      bbox_range(map, camera_pose, u, camera).value_or(camera.options().max_range_m);
  const Eigen::Vector2d dir(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d at =
      camera_pose.translation() + std::max(0.0, range - approach_distance_m) * dir;
  return {at.x(), at.y(), bearing};
}

}  // namespace vlpg
