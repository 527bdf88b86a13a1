#include "core/planning/centering/object_centering.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/options/option_checks.h"
#include "core/planning/centering/image_jacobian.h"

namespace vlpg {
namespace {

bool same_samples(const Trajectory& a, const Trajectory& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const TrajectorySample& p, const TrajectorySample& q) {
                      return p.t_s == q.t_s && p.pose == q.pose && p.v_mps == q.v_mps &&
                             p.w_radps == q.w_radps;
                    });
}

}  // namespace

void ObjectCenteringOptions::validate() const {
  const OptionChecks checks("ObjectCenteringOptions");
  checks.non_negative(w_orient, "w_orient");
  checks.non_negative(w_zoom, "w_zoom");
  checks.non_negative(d_thresh_m, "d_thresh_m");
  checks.positive(d_max_m, "d_max_m");
}

ObjectCenteringTerm::ObjectCenteringTerm(ObjectCenteringOptions options, CameraModel camera)
    : options_(options), camera_(camera) {
  options_.validate();
}

void ObjectCenteringTerm::set_observation(const Pose2& camera_pose, double bbox_u_px,
                                          double range_m) {
  if (!camera_pose.is_finite()) {
    throw std::invalid_argument("ObjectCenteringTerm::set_observation: camera_pose is not finite");
  }
  const double width = camera_.options().image_width;
  if (!std::isfinite(bbox_u_px) || bbox_u_px < 0.0 || bbox_u_px > width) {
    throw std::invalid_argument(
        "ObjectCenteringTerm::set_observation: bbox_u_px = " + std::to_string(bbox_u_px) +
        " must be in [0, " + std::to_string(width) + "]");
  }
  object_point_ = back_project(camera_pose, feature_of_observation(bbox_u_px, range_m, camera_));
  cache_valid_ = false;
}

void ObjectCenteringTerm::clear_observation() {
  object_point_.reset();
  cache_valid_ = false;
}

const std::vector<ObjectCenteringSample>& ObjectCenteringTerm::predict(
    const Trajectory& trajectory) const {
  if (cache_valid_ && same_samples(trajectory, cached_trajectory_)) return cached_samples_;
  cached_samples_.clear();
  if (object_point_ && !trajectory.empty()) {
    const std::vector<std::optional<PointFeature>> features =
        predict_point_features(trajectory, project_point(trajectory.front().pose, *object_point_));
    const std::vector<double> c_x = normalized_errors(features, camera_);
    cached_samples_.resize(trajectory.size());
    for (std::size_t k = 0; k < trajectory.size(); ++k) {
      ObjectCenteringSample& s = cached_samples_[k];
      s.c_x = c_x[k];
      if (!features[k]) continue;
      const PointFeature& f = *features[k];
      const double secant = std::sqrt(1.0 + f.x * f.x);
      s.tracked = true;
      s.d_obs_m = f.depth_m * secant;
      s.cos_theta_c = 1.0 / secant;
      if (k + 1 == trajectory.size()) continue;
      const double h_s = trajectory[k + 1].t_s - trajectory[k].t_s;
      const double rho = std::max(s.d_obs_m - options_.d_thresh_m, 0.0) / options_.d_max_m;
      s.zoom_m = trajectory[k].v_mps * std::max(s.cos_theta_c, 0.0) * h_s * rho;
    }
  }
  cached_trajectory_ = trajectory;
  cache_valid_ = true;
  return cached_samples_;
}

double ObjectCenteringTerm::segment_cost(const Trajectory& trajectory, std::size_t begin,
                                         std::size_t end) const {
  if (begin >= end || end >= trajectory.size()) {
    throw std::out_of_range("ObjectCenteringTerm::segment_cost: segment [" + std::to_string(begin) +
                            ", " + std::to_string(end) + "] of a trajectory of " +
                            std::to_string(trajectory.size()) + " samples");
  }
  if (!object_point_) return 0.0;
  const std::vector<ObjectCenteringSample>& samples = predict(trajectory);
  double zoom_m = 0.0;
  for (std::size_t k = begin; k < end; ++k) zoom_m += samples[k].zoom_m;
  const double orient =
      samples[end].c_x * samples[end].c_x - samples[begin].c_x * samples[begin].c_x;
  return options_.w_orient * orient - options_.w_zoom * zoom_m;
}

}  // namespace vlpg
