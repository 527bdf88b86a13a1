#ifndef VLPG_CORE_PLANNING_CENTERING_IMAGE_JACOBIAN_H_
#define VLPG_CORE_PLANNING_CENTERING_IMAGE_JACOBIAN_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/geometry/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/planning/trajectory.h"

namespace vlpg {

// A point feature seen by a forward-looking camera on a planar unicycle: the optical axis is
// the robot heading, camera x points to the right of the image, y down, z along the axis; the
// camera sits at the robot's rotation centre. Image columns grow rightwards, u = cx + f * x.
struct PointFeature {
  double x = 0.0;        // Normalized horizontal image coordinate X / Z, right positive.
  double depth_m = 1.0;  // Depth Z of the point along the optical axis, m, > 0.
};

// The point-feature interaction matrix (Chaumette & Hutchinson, "Visual servo control I",
// eq. 11) under the unicycle's camera twist v_c = (0, 0, v), omega_c = (0, -w, 0): a left turn
// (w > 0) is a rotation about camera -y. Returns (dx/dt in 1/s, dZ/dt in m/s), as a PointFeature,
// for 'feature' under forward speed 'v_mps' and yaw rate 'w_radps' (left positive):
//   dx/dt = x v / Z + (1 + x^2) w    (a left turn moves features right in the image),
//   dZ/dt = -v - x Z w.
PointFeature point_feature_rate(const PointFeature& feature, double v_mps, double w_radps);

// Moves 'feature' along point_feature_rate's flow for 'dt_s' seconds at constant ('v_mps',
// 'w_radps'), in closed form: the static point seen after the unicycle's arc. Returns nullopt if
// the point ends outside the region where the projection is defined (within 5 cm of the image
// plane, or more than 80 deg off the optical axis).
std::optional<PointFeature> propagate_point_feature(const PointFeature& feature, double v_mps,
                                                    double w_radps, double dt_s);

// Predicts 'initial' (the feature seen from trajectory[0]) at every sample of 'trajectory' by
// integrating the Jacobian under each sample's (v, w) until the next sample's time. Once the
// feature is lost (see propagate_point_feature) it stays nullopt for the rest of the horizon.
std::vector<std::optional<PointFeature>> predict_point_features(const Trajectory& trajectory,
                                                                const PointFeature& initial);

// Returns the feature seen at column 'u_px' (pixels) at distance 'range_m' (m, > 0) along its
// line of sight. Throws std::invalid_argument if either is not finite or range_m <= 0.
PointFeature feature_of_observation(double u_px, double range_m, const CameraModel& camera);

// Returns the feature of 'point_world' (world frame) seen from 'camera_pose' by exact
// projection; its depth is <= 0 when the point is behind the camera (then x is meaningless).
PointFeature project_point(const Pose2& camera_pose, const Eigen::Vector2d& point_world);
// Returns the world point of 'feature' (depth_m > 0) seen from 'camera_pose'.
Eigen::Vector2d back_project(const Pose2& camera_pose, const PointFeature& feature);

// Returns the normalized horizontal error c_x = x f / (width / 2) of each of 'features',
// clamped to [-1, 1]; a lost feature keeps the edge of the last one tracked (the right edge if
// none was).
std::vector<double> normalized_errors(const std::vector<std::optional<PointFeature>>& features,
                                      const CameraModel& camera);

// Returns the normalized horizontal error c_x = (u - width / 2) / (width / 2) of the bounding
// box centre, seen at column 'u0_px' and range 'range_m' from trajectory[0], at every sample of
// 'trajectory' (paper Sec. IV-A). Clamped to [-1, 1]: beyond the image edge, or once lost, the
// error stays at the edge it left by.
std::vector<double> predict_bbox_centres(const Trajectory& trajectory, double u0_px, double range_m,
                                         const CameraModel& camera);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_CENTERING_IMAGE_JACOBIAN_H_
