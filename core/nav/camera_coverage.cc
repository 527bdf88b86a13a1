#include "core/nav/camera_coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/options/option_checks.h"

namespace vlpg {
namespace {

// Viewpoint candidates tested for a line of sight, nearest first.
constexpr int kMaxSightChecks = 4096;

// Whether every cell on the grid line from 'from' to 'to' (Bresenham, both ends excluded) is
// known free in 'map'.
bool line_of_sight(const OccupancyGrid& map, CellIndex from, CellIndex to) {
  const int dx = std::abs(to.x - from.x);
  const int dy = -std::abs(to.y - from.y);
  const int sx = from.x < to.x ? 1 : -1;
  const int sy = from.y < to.y ? 1 : -1;
  int error = dx + dy;
  CellIndex c = from;
  while (true) {
    const int e2 = 2 * error;
    if (e2 >= dy) {
      error += dy;
      c.x += sx;
    }
    if (e2 <= dx) {
      error += dx;
      c.y += sy;
    }
    if (c == to) return true;
    if (!map.is_free(c)) return false;
  }
}

// The reachable cell nearest the robot (by 'distances') that looks at 'aim' from within the
// view distances with a clear line of sight.
void find_viewpoint(const OccupancyGrid& map, const Costmap& costmap,
                    std::span<const float> distances, const CameraCoverageOptions& o,
                    CoverageTarget& target) {
  const CellIndex aim = map.world_to_cell_unchecked(target.aim);
  const int r = static_cast<int>(std::ceil(o.view_distance_m / map.resolution()));
  std::vector<std::pair<float, CellIndex>> candidates;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const CellIndex c{aim.x + dx, aim.y + dy};
      if (!map.in_bounds(c)) continue;
      const float d = distances[static_cast<std::size_t>(map.linear_index(c))];
      const double from_aim = (map.cell_center(c) - target.aim).norm();
      if (std::isfinite(d) && from_aim <= o.view_distance_m && from_aim >= o.min_view_distance_m &&
          costmap.clearance_m(c) >= o.viewpoint_clearance_m) {
        candidates.emplace_back(d, c);
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::size_t checks = std::min<std::size_t>(candidates.size(), kMaxSightChecks);
  for (std::size_t k = 0; k < checks; ++k) {
    const auto& [d, c] = candidates[k];
    if (!line_of_sight(map, c, aim)) continue;
    const Eigen::Vector2d p = map.cell_center(c);
    const Eigen::Vector2d look = target.aim - p;
    target.viewpoint = Pose2{p.x(), p.y(), std::atan2(look.y(), look.x())};
    target.path_m = d;
    return;
  }
}

}  // namespace

void CameraCoverageOptions::validate() const {
  const OptionChecks checks("CameraCoverageOptions");
  checks.positive(range_m, "range_m");
  checks.require(hfov_rad > 0.0 && hfov_rad < kPi, "hfov_rad", hfov_rad, "in (0, pi)");
  checks.positive(min_target_m2, "min_target_m2");
  checks.positive(view_distance_m, "view_distance_m");
  checks.require(min_view_distance_m >= 0.0 && min_view_distance_m < view_distance_m,
                 "min_view_distance_m", min_view_distance_m, "in [0, view_distance_m)");
  checks.positive(heading_tolerance_rad, "heading_tolerance_rad");
  checks.non_negative(viewpoint_clearance_m, "viewpoint_clearance_m");
  checks.non_negative(planning_margin_m, "planning_margin_m");
  checks.non_negative(map_refresh_s, "map_refresh_s");
}

CameraCoverage::CameraCoverage(const CameraCoverageOptions& options)
    : options_(validated(options)) {}

void CameraCoverage::mark(const OccupancyGrid& map, std::uint64_t map_version,
                          const Pose2& camera_pose, double now_s) {
  const bool other_frame =
      !map_ || map.width() != map_->width() || map.height() != map_->height() ||
      map.resolution() != map_->resolution() || !(map.origin() == map_->origin());
  if (other_frame) {
    if (map_) ++resets_;
    state_.assign(map.data().size(), kUnseen);
  }
  if (other_frame ||
      (map_version != map_version_ && now_s - map_time_s_ >= options_.map_refresh_s)) {
    map_ = std::make_unique<OccupancyGrid>(map);
    FovOptions fov;
    fov.hfov_rad = options_.hfov_rad;
    fov.max_range_m = options_.range_m;
    fov.unknown_blocks = true;
    rasterizer_.emplace(*map_, fov);
    map_version_ = map_version;
    map_time_s_ = now_s;
  }
  if (!camera_pose.is_finite()) return;
  rasterizer_->rasterize(camera_pose, lit_);
  for (const std::int32_t i : lit_) {
    std::uint8_t& s = state_[static_cast<std::size_t>(i)];
    if (s == kUnseen && map.is_free(map.cell_of_index(i))) s = kSeen;
  }
}

void CameraCoverage::give_up(std::span<const std::int32_t> cells) {
  for (const std::int32_t i : cells) {
    if (i >= 0 && static_cast<std::size_t>(i) < state_.size() && !seen(i)) {
      state_[static_cast<std::size_t>(i)] = kGivenUp;
    }
  }
}

std::vector<CoverageTarget> coverage_targets(const OccupancyGrid& map, const Costmap& costmap,
                                             std::span<const float> distances,
                                             const CameraCoverage& coverage) {
  const CameraCoverageOptions& o = coverage.options();
  const std::size_t n = map.data().size();
  std::vector<std::uint8_t> open(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto j = static_cast<std::int32_t>(i);
    open[i] = map.is_free(map.cell_of_index(j)) && !coverage.seen(j) && !coverage.given_up(j);
  }
  const auto min_cells = static_cast<std::size_t>(std::ceil(o.min_target_m2 / map.cell_area()));
  std::vector<CoverageTarget> targets;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (!open[seed]) continue;
    CoverageTarget t;
    t.cells.push_back(static_cast<std::int32_t>(seed));
    open[seed] = 0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < t.cells.size(); ++k) {
      const CellIndex c = map.cell_of_index(t.cells[k]);
      sum += map.cell_center(c);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const CellIndex m{c.x + dx, c.y + dy};
          if (!map.in_bounds(m)) continue;
          const std::int32_t j = map.linear_index(m);
          if (!open[static_cast<std::size_t>(j)]) continue;
          open[static_cast<std::size_t>(j)] = 0;
          t.cells.push_back(j);
        }
      }
    }
    if (t.cells.size() < min_cells) continue;
    const Eigen::Vector2d centroid = sum / static_cast<double>(t.cells.size());
    double best = std::numeric_limits<double>::infinity();
    for (const std::int32_t i : t.cells) {
      const Eigen::Vector2d p = map.cell_center(map.cell_of_index(i));
      if ((p - centroid).squaredNorm() < best) {
        best = (p - centroid).squaredNorm();
        t.aim = p;
      }
    }
    find_viewpoint(map, costmap, distances, o, t);
    targets.push_back(std::move(t));
  }
  std::stable_sort(
      targets.begin(), targets.end(), [](const CoverageTarget& a, const CoverageTarget& b) {
        const double da = a.viewpoint ? a.path_m : std::numeric_limits<double>::infinity();
        const double db = b.viewpoint ? b.path_m : std::numeric_limits<double>::infinity();
        return da < db;
      });
  return targets;
}

std::vector<std::int32_t> connected_free_cells(const OccupancyGrid& map, CellIndex start) {
  if (!map.in_bounds(start) || !map.is_free(start)) return {};
  std::vector<std::uint8_t> seen(map.data().size(), 0);
  std::vector<std::int32_t> cells{map.linear_index(start)};
  seen[static_cast<std::size_t>(cells[0])] = 1;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const CellIndex c = map.cell_of_index(cells[k]);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex m{c.x + dx, c.y + dy};
        if (!map.in_bounds(m) || !map.is_free(m)) continue;
        const std::int32_t j = map.linear_index(m);
        if (seen[static_cast<std::size_t>(j)]) continue;
        seen[static_cast<std::size_t>(j)] = 1;
        cells.push_back(j);
      }
    }
  }
  return cells;
}

}  // namespace vlpg
