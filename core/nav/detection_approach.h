#ifndef VLPG_CORE_NAV_DETECTION_APPROACH_H_
#define VLPG_CORE_NAV_DETECTION_APPROACH_H_

#include "core/geometry/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/perception/detection.h"

namespace vlpg {

// Where to stand to look at what 'detection' boxed in the frame taken at 'camera_pose': on the
// line of sight of the box centre, 'approach_distance_m' short of where that ray meets the first
// occupied cell of 'map' (the camera's max range when it meets none; the camera itself when the
// object is nearer), facing along the ray. The frontier baseline's and a mission search's
// approach: the mission's navigation and centering take it from there.
Pose2 detection_approach(const OccupancyGrid& map, const Pose2& camera_pose,
                         const Detection& detection, const CameraModel& camera,
                         double approach_distance_m);

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_DETECTION_APPROACH_H_
