#include "core/search/viewpoint_sampler.h"

#include <Eigen/Core>
#include <cmath>

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"

namespace vlpg {

void ViewpointSamplerOptions::validate() const {
  const OptionChecks checks("ViewpointSamplerOptions");
  checks.require(sample_count > 0, "sample_count", sample_count, "> 0");
  checks.non_negative(robot_radius_m, "robot_radius_m");
  checks.non_negative(heading_jitter_rad, "heading_jitter_rad");
}

ViewpointSampler::ViewpointSampler(const ViewpointSamplerOptions& options)
    : options_(options), rng_(options.seed) {
  options_.validate();
}

std::vector<std::int32_t> ViewpointSampler::reachable_cells(const OccupancyGrid& window,
                                                            const DistanceField& clearance,
                                                            const Pose2& robot) const {
  std::vector<std::int32_t> order;
  const std::optional<CellIndex> start = window.world_to_cell(robot.translation());
  if (!start) return order;
  const auto passable = [&](CellIndex c) {
    return window.in_bounds(c) && window.is_free(c) && clearance.at(c) >= options_.robot_radius_m;
  };
  // The robot's own cell is where the search starts even when it stands close to a wall.
  std::vector<std::uint8_t> visited(window.data().size(), 0);
  std::vector<std::int32_t> queue{window.linear_index(*start)};
  visited[static_cast<std::size_t>(queue.front())] = 1;
  constexpr int kDx[4] = {1, -1, 0, 0};
  constexpr int kDy[4] = {0, 0, 1, -1};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const CellIndex c = window.cell_of_index(queue[head]);
    if (passable(c)) order.push_back(queue[head]);
    for (int k = 0; k < 4; ++k) {
      const CellIndex n{c.x + kDx[k], c.y + kDy[k]};
      if (!passable(n)) continue;
      const std::int32_t i = window.linear_index(n);
      if (visited[static_cast<std::size_t>(i)]) continue;
      visited[static_cast<std::size_t>(i)] = 1;
      queue.push_back(i);
    }
  }
  return order;
}

std::vector<Pose2> ViewpointSampler::sample(const OccupancyGrid& window,
                                            const DistanceField& clearance, const Pose2& robot,
                                            const ProbabilityMap& map) {
  const std::vector<std::int32_t> cells = reachable_cells(window, clearance, robot);
  std::vector<Pose2> poses;
  if (cells.empty()) return poses;
  const std::vector<double> weights = map.raised_mass();
  double mass = 0.0;
  for (const double w : weights) mass += w;
  std::discrete_distribution<std::int32_t> target(weights.begin(), weights.end());
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  std::uniform_real_distribution<double> jitter(-options_.heading_jitter_rad,
                                                options_.heading_jitter_rad);
  std::uniform_real_distribution<double> uniform_heading(-kPi, kPi);
  poses.reserve(static_cast<std::size_t>(options_.sample_count));
  for (int s = 0; s < options_.sample_count; ++s) {
    const Eigen::Vector2d p = window.cell_center(window.cell_of_index(cells[pick(rng_)]));
    double heading = uniform_heading(rng_);
    if (mass > 0.0) {
      const Eigen::Vector2d to = window.cell_center(window.cell_of_index(target(rng_))) - p;
      heading = std::atan2(to.y(), to.x()) + jitter(rng_);
    }
    poses.push_back(Pose2{p.x(), p.y(), wrap_angle(heading)});
  }
  return poses;
}

}  // namespace vlpg
