#include "core/search/viewpoint_cost.h"

#include <algorithm>
#include <cmath>

#include "core/options/option_checks.h"

namespace vlpg {

void ViewpointCostOptions::validate() const {
  const OptionChecks checks("ViewpointCostOptions");
  checks.non_negative(w_d, "w_d");
  checks.non_negative(w_q, "w_q");
  checks.non_negative(w_obs, "w_obs");
  checks.require(quality_mode == QualityMode::kRayFan || quality_mode == QualityMode::kPaperFovSum,
                 "quality_mode", static_cast<double>(quality_mode), "kRayFan or kPaperFovSum");
  checks.require(fan_ray_count >= 2, "fan_ray_count", fan_ray_count, ">= 2");
  checks.positive(fan_step_cells, "fan_step_cells");
}

ViewpointCost::ViewpointCost(const OccupancyGrid& window, const FovOptions& fov,
                             const ViewpointCostOptions& options)
    : window_(&window), fov_(fov), options_(options), rasterizer_(window, fov) {
  options_.validate();
  samples_per_ray_ =
      std::max(1, static_cast<int>(std::floor(fov_.max_range_m / window.resolution() /
                                              options_.fan_step_cells)));
  for (int k = 0; k < options_.fan_ray_count; ++k) {
    const double a = fov_.hfov_rad * (static_cast<double>(k) / (options_.fan_ray_count - 1) - 0.5);
    ray_directions_.push_back(options_.fan_step_cells * Eigen::Vector2d{std::cos(a), std::sin(a)});
  }
  blocking_.resize(window.data().size());
  for (std::size_t i = 0; i < blocking_.size(); ++i) {
    const std::int8_t v = window.data()[i];
    blocking_[i] =
        (v >= OccupancyGrid::kOccupiedThreshold || (fov_.unknown_blocks && v < 0)) ? 1 : 0;
  }
}

ViewpointCost::Terms ViewpointCost::evaluate(const Pose2& viewpoint, const Pose2& robot,
                                             const ProbabilityMap& map,
                                             const DistanceField& clearance) {
  Terms t;
  t.distance = (viewpoint.translation() - robot.translation()).squaredNorm();
  t.quality = quality(viewpoint, map);
  const double d_o = clearance.interpolate(viewpoint.translation());
  t.obstacle = std::exp(-d_o * d_o);
  t.total = options_.w_d * t.distance + options_.w_q * t.quality + options_.w_obs * t.obstacle;
  return t;
}

double ViewpointCost::quality(const Pose2& viewpoint, const ProbabilityMap& map) {
  return options_.quality_mode == QualityMode::kRayFan ? ray_fan_quality(viewpoint, map)
                                                       : paper_fov_quality(viewpoint, map);
}

double ViewpointCost::ray_fan_quality(const Pose2& viewpoint, const ProbabilityMap& map) const {
  // Rays step in 16.16 fixed point: the inner loop is an add, a shift and two loads.
  constexpr double kOne = 65536.0;
  const Eigen::Vector2d g = window_->world_to_grid(viewpoint.translation());
  // Like FovRasterizer, a camera outside the window sees nothing (this also keeps g in range).
  if (!(g.x() >= 0.0 && g.y() >= 0.0 && g.x() < window_->width() && g.y() < window_->height())) {
    return 1.0;
  }
  const auto gx = static_cast<std::int32_t>(std::lround(g.x() * kOne));
  const auto gy = static_cast<std::int32_t>(std::lround(g.y() * kOne));
  const auto w = static_cast<unsigned>(window_->width());
  const auto h = static_cast<unsigned>(window_->height());
  const float* p_nl = map.p_nl_values().data();
  const std::uint8_t* blocking = blocking_.data();
  const double c = std::cos(viewpoint.theta);
  const double sn = std::sin(viewpoint.theta);
  float seen_sum = 0.0f;  // Sum of 1 - p_l = p_nl over the samples up to the first blocker.
  int seen_count = 0;
  for (std::size_t k = 0; k < ray_directions_.size(); ++k) {
    const Eigen::Vector2d& d = ray_directions_[k];  // Step in the viewpoint's frame, cells.
    const auto dx = static_cast<std::int32_t>(std::lround((c * d.x() - sn * d.y()) * kOne));
    const auto dy = static_cast<std::int32_t>(std::lround((sn * d.x() + c * d.y()) * kOne));
    std::int32_t x = gx;
    std::int32_t y = gy;
    for (int s = 0; s < samples_per_ray_; ++s) {
      x += dx;
      y += dy;
      const auto cx = static_cast<unsigned>(x >> 16);
      const auto cy = static_cast<unsigned>(y >> 16);
      if (cx >= w || cy >= h) break;
      const std::size_t i = cy * w + cx;
      seen_sum += p_nl[i];
      ++seen_count;
      if (blocking[i]) break;
    }
  }
  // Every sample not reached counts as unseen: 1 - 0.
  const int total = static_cast<int>(ray_directions_.size()) * samples_per_ray_;
  return (double{seen_sum} + static_cast<double>(total - seen_count)) / total;
}

double ViewpointCost::paper_fov_quality(const Pose2& viewpoint, const ProbabilityMap& map) {
  rasterizer_.rasterize(viewpoint, fov_cells_);
  double sum = 0.0;
  for (const std::int32_t i : fov_cells_) sum += map.p_nl(i);  // 1 - p_l = p_nl.
  return sum;
}

}  // namespace vlpg
