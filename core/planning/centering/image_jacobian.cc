#include "core/planning/centering/image_jacobian.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

// Below this |w dt|, rad, the arc is taken as straight (its chord and arc differ by ~1e-18 m).
constexpr double kStraightTurnRad = 1e-9;
// A point closer than this to the image plane (or behind it) has no usable projection, m.
constexpr double kMinDepthM = 0.05;
// tan(80 deg): beyond it the projection diverges towards 90 deg, and the feature is far outside
// the field of view of any camera the planner drives.
constexpr double kMaxAbsX = 5.671281819617709;

bool is_valid(const PointFeature& f) {
  return std::isfinite(f.x) && std::isfinite(f.depth_m) && f.depth_m >= kMinDepthM &&
         std::abs(f.x) <= kMaxAbsX;
}

}  // namespace

PointFeature point_feature_rate(const PointFeature& feature, double v_mps, double w_radps) {
  const double x = feature.x;
  const double z = feature.depth_m;
  return {x * v_mps / z + (1.0 + x * x) * w_radps, -v_mps - x * z * w_radps};
}

std::optional<PointFeature> propagate_point_feature(const PointFeature& feature, double v_mps,
                                                    double w_radps, double dt_s) {
  if (!is_valid(feature)) return std::nullopt;
  if (dt_s <= 0.0) return feature;
  // The exact solution of point_feature_rate's flow: the static point, in the robot frame
  // (a forward, b left; camera Z = a, X = -b), seen after the unicycle's arc of (v, w, dt).
  const double turn = w_radps * dt_s;
  const double sin_turn = std::sin(turn);
  const double cos_turn = std::cos(turn);
  const bool straight = std::abs(turn) < kStraightTurnRad;
  const double ta = straight ? v_mps * dt_s : v_mps / w_radps * sin_turn;
  const double tb = straight ? 0.0 : v_mps / w_radps * (1.0 - cos_turn);
  const double a = feature.depth_m - ta;
  const double b = -feature.x * feature.depth_m - tb;
  const double a_new = cos_turn * a + sin_turn * b;
  const double b_new = -sin_turn * a + cos_turn * b;
  if (a_new < kMinDepthM) return std::nullopt;
  const PointFeature moved{-b_new / a_new, a_new};
  if (!is_valid(moved)) return std::nullopt;
  return moved;
}

std::vector<std::optional<PointFeature>> predict_point_features(const Trajectory& trajectory,
                                                                const PointFeature& initial) {
  std::vector<std::optional<PointFeature>> out;
  out.reserve(trajectory.size());
  if (trajectory.empty()) return out;
  out.push_back(is_valid(initial) ? std::optional<PointFeature>(initial) : std::nullopt);
  for (std::size_t k = 1; k < trajectory.size(); ++k) {
    const TrajectorySample& s = trajectory[k - 1];
    const std::optional<PointFeature>& previous = out.back();
    out.push_back(
        previous ? propagate_point_feature(*previous, s.v_mps, s.w_radps, trajectory[k].t_s - s.t_s)
                 : std::nullopt);
  }
  return out;
}

PointFeature feature_of_observation(double u_px, double range_m, const CameraModel& camera) {
  if (!std::isfinite(u_px)) {
    throw std::invalid_argument("feature_of_observation: u_px = " + std::to_string(u_px) +
                                " must be finite");
  }
  if (!std::isfinite(range_m) || range_m <= 0.0) {
    throw std::invalid_argument("feature_of_observation: range_m = " + std::to_string(range_m) +
                                " must be finite and > 0");
  }
  const double x = (u_px - 0.5 * camera.options().image_width) / camera.focal_px();
  return {x, range_m / std::sqrt(1.0 + x * x)};
}

PointFeature project_point(const Pose2& camera_pose, const Eigen::Vector2d& point_world) {
  // Robot frame: a forward, b left; camera frame: Z = a, X = -b.
  const Eigen::Vector2d p = camera_pose.inverse().transform_point(point_world);
  return {-p.y() / p.x(), p.x()};
}

Eigen::Vector2d back_project(const Pose2& camera_pose, const PointFeature& feature) {
  return camera_pose.transform_point({feature.depth_m, -feature.x * feature.depth_m});
}

std::vector<double> normalized_errors(const std::vector<std::optional<PointFeature>>& features,
                                      const CameraModel& camera) {
  const double half_width_x = 0.5 * camera.options().image_width / camera.focal_px();
  std::vector<double> c_x;
  c_x.reserve(features.size());
  double last = 1.0;
  for (const std::optional<PointFeature>& f : features) {
    if (f) last = std::clamp(f->x / half_width_x, -1.0, 1.0);
    c_x.push_back(f ? last : std::copysign(1.0, last));
  }
  return c_x;
}

std::vector<double> predict_bbox_centres(const Trajectory& trajectory, double u0_px, double range_m,
                                         const CameraModel& camera) {
  const PointFeature initial = feature_of_observation(u0_px, range_m, camera);
  return normalized_errors(predict_point_features(trajectory, initial), camera);
}

}  // namespace vlpg
