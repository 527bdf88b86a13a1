#include "core/planning/global/grid_search_query.h"

#include <cmath>
#include <optional>

#include "core/planning/global/planner_error.h"

namespace vlpg {
namespace {

// Positions nearer than this are the same point, metres.
constexpr double kSamePointM = 1e-9;

std::optional<CellIndex> cell_of(const Costmap& costmap, const Pose2& pose) {
  if (!pose.is_finite()) return std::nullopt;
  return costmap.world_to_cell(pose.translation());
}

void append_point(std::vector<Pose2>& waypoints, const Eigen::Vector2d& p) {
  const Pose2& last = waypoints.back();
  if ((p - last.translation()).norm() < kSamePointM) return;
  waypoints.push_back({p.x(), p.y(), std::atan2(p.y() - last.y, p.x() - last.x)});
}

}  // namespace

GridQuery resolve_grid_query(const Costmap& costmap, const Pose2& start, const Pose2& goal) {
  const std::optional<CellIndex> start_cell = cell_of(costmap, start);
  if (!start_cell) throw StartOutsideMap(start, costmap.width(), costmap.height());
  const std::optional<CellIndex> goal_cell = cell_of(costmap, goal);
  if (!goal_cell) throw GoalOutsideMap(goal, costmap.width(), costmap.height());
  const double radius = costmap.options().robot_radius_m;
  if (costmap.is_lethal(*start_cell)) {
    throw StartOccupied(start, *start_cell, costmap.clearance_m(*start_cell), radius);
  }
  if (costmap.is_lethal(*goal_cell)) {
    throw GoalOccupied(goal, *goal_cell, costmap.clearance_m(*goal_cell), radius);
  }
  return {*start_cell, *goal_cell, costmap.linear_index(*start_cell),
          costmap.linear_index(*goal_cell)};
}

Path make_grid_path(const Costmap& costmap, const Pose2& start, const Pose2& goal,
                    const std::vector<std::int32_t>& cells, std::int64_t expansions,
                    double search_cost_cells) {
  Path path;
  path.expansions = expansions;
  path.search_cost = search_cost_cells * costmap.resolution();
  path.waypoints.push_back(start);
  if (cells.size() > 1) {
    for (const std::int32_t i : cells) {
      append_point(path.waypoints, costmap.cell_center(costmap.cell_of_index(i)));
    }
  }
  if (path.waypoints.size() > 1 &&
      (goal.translation() - path.waypoints.back().translation()).norm() < kSamePointM) {
    path.waypoints.back() = goal;
  } else {
    path.waypoints.push_back(goal);
  }
  return path;
}

}  // namespace vlpg
