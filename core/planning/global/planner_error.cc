#include "core/planning/global/planner_error.h"

#include <cstdio>

namespace vlpg {
namespace {

std::string format_pose(const Pose2& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "(x=%.3f m, y=%.3f m, theta=%.3f rad)", p.x, p.y, p.theta);
  return buffer;
}

std::string format_cell(CellIndex c) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "(%d, %d)", c.x, c.y);
  return buffer;
}

std::string format_metres(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3f m", value);
  return buffer;
}

std::string outside_message(const char* what, const Pose2& p, int width, int height) {
  return std::string(what) + " pose " + format_pose(p) + " lies outside the " +
         std::to_string(width) + "x" + std::to_string(height) + "-cell map" +
         (p.is_finite() ? "" : " (not finite)");
}

std::string occupied_message(const char* what, const Pose2& p, CellIndex cell, double clearance_m,
                             double robot_radius_m) {
  return std::string(what) + " pose " + format_pose(p) + " lies in lethal cell " +
         format_cell(cell) + ": " + format_metres(clearance_m) +
         " from the nearest obstacle, robot radius " + format_metres(robot_radius_m);
}

}  // namespace

StartOutsideMap::StartOutsideMap(const Pose2& start, int width, int height)
    : PlannerError(outside_message("start", start, width, height)), start_(start) {}

GoalOutsideMap::GoalOutsideMap(const Pose2& goal, int width, int height)
    : PlannerError(outside_message("goal", goal, width, height)), goal_(goal) {}

StartOccupied::StartOccupied(const Pose2& start, CellIndex cell, double clearance_m,
                             double robot_radius_m)
    : PlannerError(occupied_message("start", start, cell, clearance_m, robot_radius_m)),
      start_(start),
      cell_(cell) {}

GoalOccupied::GoalOccupied(const Pose2& goal, CellIndex cell, double clearance_m,
                           double robot_radius_m)
    : PlannerError(occupied_message("goal", goal, cell, clearance_m, robot_radius_m)),
      goal_(goal),
      cell_(cell) {}

NoPathFound::NoPathFound(const Pose2& start, const Pose2& goal, std::int64_t expansions,
                         const std::string& reason)
    : PlannerError("no path from " + format_pose(start) + " to " + format_pose(goal) + " after " +
                   std::to_string(expansions) + " expansions: " + reason),
      start_(start),
      goal_(goal),
      expansions_(expansions) {}

}  // namespace vlpg
