#ifndef VLPG_CORE_PLANNING_CENTERING_BBOX_DEPTH_H_
#define VLPG_CORE_PLANNING_CENTERING_BBOX_DEPTH_H_

#include <optional>

#include "core/geometry/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

struct BboxDepthOptions {
  double max_range_m = CameraOptions{}.max_range_m;  // Rays stop here, m, > 0 (camera range).
  bool unknown_blocks = false;  // Unknown cells stop the ray like occupied ones.

  // Throws std::invalid_argument naming the first field that is out of its range.
  void validate() const;
};

// Walks the ray from 'origin' (world frame) along the world heading 'heading_rad' through every
// cell it crosses (Amanatides-Woo) and returns the distance, m, at which it enters the first
// occupied cell (unknown too if 'options.unknown_blocks'): 0 if 'origin' lies in one. Returns
// nullopt if nothing is hit within 'options.max_range_m', the ray leaves the grid first, or
// 'origin' is outside the grid. Throws std::invalid_argument on invalid options or a
// non-finite 'origin' or 'heading_rad'.
std::optional<double> raycast_range(const OccupancyGrid& grid, const Eigen::Vector2d& origin,
                                    double heading_rad, const BboxDepthOptions& options);

// The range, m, along the line of sight of image column 'bbox_u_px' (the bounding box centre)
// from 'camera_pose' (world frame, theta along the optical axis) to the first occupied cell:
// the depth that seeds the image-Jacobian prediction (paper Sec. IV-A). Nullopt as for
// raycast_range; the rays stop at the camera's max range.
std::optional<double> bbox_range(const OccupancyGrid& grid, const Pose2& camera_pose,
                                 double bbox_u_px, const CameraModel& camera,
                                 bool unknown_blocks = false);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_CENTERING_BBOX_DEPTH_H_
