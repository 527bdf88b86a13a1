#include "core/planning/centering/image_jacobian.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

// The longest RK4 substep, s: at |x| = tan(80 deg) the feature moves ~33 w per second, so
// 10 ms keeps the step well inside RK4's stability region at the unicycle's yaw rates.
constexpr double kMaxSubstepS = 0.01;
// A point closer than this to the image plane (or behind it) has no usable projection, m.
constexpr double kMinDepthM = 0.05;
// tan(80 deg): beyond it the projection diverges towards 90 deg, and the feature is far outside
// the field of view of any camera the planner drives.
constexpr double kMaxAbsX = 5.671281819617709;

bool is_valid(const PointFeature& f) {
  return std::isfinite(f.x) && std::isfinite(f.depth_m) && f.depth_m >= kMinDepthM &&
         std::abs(f.x) <= kMaxAbsX;
}

PointFeature axpy(const PointFeature& f, double h, const PointFeature& rate) {
  return {f.x + h * rate.x, f.depth_m + h * rate.depth_m};
}

PointFeature rk4_step(const PointFeature& f, double v, double w, double h) {
  const PointFeature k1 = point_feature_rate(f, v, w);
  const PointFeature k2 = point_feature_rate(axpy(f, 0.5 * h, k1), v, w);
  const PointFeature k3 = point_feature_rate(axpy(f, 0.5 * h, k2), v, w);
  const PointFeature k4 = point_feature_rate(axpy(f, h, k3), v, w);
  return {f.x + h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x),
          f.depth_m + h / 6.0 * (k1.depth_m + 2.0 * k2.depth_m + 2.0 * k3.depth_m + k4.depth_m)};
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
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt_s / kMaxSubstepS)));
  const double h = dt_s / substeps;
  PointFeature f = feature;
  for (int i = 0; i < substeps; ++i) {
    f = rk4_step(f, v_mps, w_radps, h);
    if (!is_valid(f)) return std::nullopt;
  }
  return f;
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
