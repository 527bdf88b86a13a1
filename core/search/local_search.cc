#include "core/search/local_search.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/options/option_checks.h"

namespace vlpg {

void LocalSearchOptions::validate() const {
  window.validate();
  fov.validate();
  probability.validate();
  sampler.validate();
  cost.validate();
  if (max_replans < 1) {
    throw std::invalid_argument("LocalSearchOptions.max_replans = " + std::to_string(max_replans) +
                                " must be >= 1");
  }
}

LocalSearch::LocalSearch(const OccupancyGrid& global_map, const Pose2& centre,
                         std::span<const Pose2> cluster, const LocalSearchOptions& options)
    : options_(validated(options)),
      window_(std::make_unique<const OccupancyGrid>(
          extract_local_window(global_map, centre.translation(), options_.window))),
      clearance_(*window_, options_.clearance),
      rasterizer_(*window_, options_.fov),
      map_(*window_, options_.probability),
      sampler_(options_.sampler),
      cost_(*window_, options_.fov, options_.cost) {
  for (const Pose2& viewpoint : cluster) {
    rasterizer_.rasterize(viewpoint, fov_cells_);
    map_.add_cluster_viewpoint(fov_cells_);
  }
}

std::optional<Pose2> LocalSearch::plan_next(const Pose2& robot_pose) {
  if (exhausted()) return std::nullopt;
  ++replans_;
  const std::vector<Pose2> samples = sampler_.sample(*window_, clearance_, robot_pose, map_);
  std::optional<Pose2> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const Pose2& sample : samples) {
    const double j = cost_.evaluate(sample, robot_pose, map_, clearance_).total;
    if (std::isfinite(j) && j < best_cost) {
      best_cost = j;
      best = sample;
    }
  }
  return best;
}

void LocalSearch::report_miss(const Pose2& pose_seen) {
  rasterizer_.rasterize(pose_seen, fov_cells_);
  map_.decay_seen(fov_cells_);
}

}  // namespace vlpg
