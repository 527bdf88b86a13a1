#include "core/planning/centering/bbox_depth.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/options/option_checks.h"

namespace vlpg {
namespace {

bool blocks(const OccupancyGrid& grid, CellIndex c, bool unknown_blocks) {
  return grid.is_occupied(c) || (unknown_blocks && grid.is_unknown(c));
}

// One axis of the DDA: the ray parameter (m) at the next cell boundary, the parameter between
// boundaries, and the cell step.
struct AxisWalk {
  double t_next = std::numeric_limits<double>::infinity();
  double t_delta = std::numeric_limits<double>::infinity();
  int step = 0;
};

// 'position' in cells, 'direction' in cells per metre, 'cell' = floor(position).
AxisWalk start_axis(double position, double direction, int cell) {
  AxisWalk walk;
  if (direction > 0.0) {
    walk = {(cell + 1 - position) / direction, 1.0 / direction, 1};
  } else if (direction < 0.0) {
    walk = {(cell - position) / direction, -1.0 / direction, -1};
  }
  return walk;
}

}  // namespace

void BboxDepthOptions::validate() const {
  const OptionChecks checks("BboxDepthOptions");
  checks.positive(max_range_m, "max_range_m");
}

std::optional<double> raycast_range(const OccupancyGrid& grid, const Eigen::Vector2d& origin,
                                    double heading_rad, const BboxDepthOptions& options) {
  options.validate();
  if (!origin.allFinite() || !std::isfinite(heading_rad)) {
    throw std::invalid_argument("raycast_range: origin (" + std::to_string(origin.x()) + ", " +
                                std::to_string(origin.y()) + ") and heading_rad " +
                                std::to_string(heading_rad) + " must be finite");
  }
  const std::optional<CellIndex> start = grid.world_to_cell(origin);
  if (!start) return std::nullopt;
  if (blocks(grid, *start, options.unknown_blocks)) return 0.0;
  // Grid-frame position (cells) and direction (cells per metre), so a rotated origin works.
  const Eigen::Vector2d position = grid.world_to_grid(origin);
  const Eigen::Vector2d unit(std::cos(heading_rad), std::sin(heading_rad));
  const Eigen::Vector2d direction = grid.world_to_grid(origin + unit) - position;
  CellIndex cell = *start;
  AxisWalk wx = start_axis(position.x(), direction.x(), cell.x);
  AxisWalk wy = start_axis(position.y(), direction.y(), cell.y);
  while (true) {
    const bool step_x = wx.t_next < wy.t_next;
    const double t = step_x ? wx.t_next : wy.t_next;
    if (t > options.max_range_m) return std::nullopt;
    if (step_x) {
      cell.x += wx.step;
      wx.t_next += wx.t_delta;
    } else {
      cell.y += wy.step;
      wy.t_next += wy.t_delta;
    }
    if (!grid.in_bounds(cell)) return std::nullopt;
    if (blocks(grid, cell, options.unknown_blocks)) return t;
  }
}

std::optional<double> bbox_range(const OccupancyGrid& grid, const Pose2& camera_pose,
                                 double bbox_u_px, const CameraModel& camera, bool unknown_blocks) {
  BboxDepthOptions options;
  options.max_range_m = camera.options().max_range_m;
  options.unknown_blocks = unknown_blocks;
  const double heading = camera_pose.theta + camera.bearing_of_column(bbox_u_px);
  return raycast_range(grid, camera_pose.translation(), heading, options);
}

}  // namespace vlpg
