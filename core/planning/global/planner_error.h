#ifndef VLPG_CORE_PLANNING_GLOBAL_PLANNER_ERROR_H_
#define VLPG_CORE_PLANNING_GLOBAL_PLANNER_ERROR_H_

#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

// An expected global-planning failure; every subclass's message names the offending values.
class PlannerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The start pose is not finite or lies outside a 'width' x 'height' cell map.
class StartOutsideMap : public PlannerError {
 public:
  StartOutsideMap(const Pose2& start, int width, int height);
  const Pose2& start() const { return start_; }

 private:
  Pose2 start_;
};

// The goal pose is not finite or lies outside a 'width' x 'height' cell map.
class GoalOutsideMap : public PlannerError {
 public:
  GoalOutsideMap(const Pose2& goal, int width, int height);
  const Pose2& goal() const { return goal_; }

 private:
  Pose2 goal_;
};

// The start pose lies in lethal 'cell', 'clearance_m' from the nearest obstacle.
class StartOccupied : public PlannerError {
 public:
  StartOccupied(const Pose2& start, CellIndex cell, double clearance_m, double robot_radius_m);
  const Pose2& start() const { return start_; }
  CellIndex cell() const { return cell_; }

 private:
  Pose2 start_;
  CellIndex cell_;
};

// The goal pose lies in lethal 'cell', 'clearance_m' from the nearest obstacle.
class GoalOccupied : public PlannerError {
 public:
  GoalOccupied(const Pose2& goal, CellIndex cell, double clearance_m, double robot_radius_m);
  const Pose2& goal() const { return goal_; }
  CellIndex cell() const { return cell_; }

 private:
  Pose2 goal_;
  CellIndex cell_;
};

// No collision-free path joins 'start' and 'goal' (after 'expansions' expanded nodes).
class NoPathFound : public PlannerError {
 public:
  NoPathFound(const Pose2& start, const Pose2& goal, std::int64_t expansions,
              const std::string& reason);
  const Pose2& start() const { return start_; }
  const Pose2& goal() const { return goal_; }
  std::int64_t expansions() const { return expansions_; }

 private:
  Pose2 start_;
  Pose2 goal_;
  std::int64_t expansions_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_GLOBAL_PLANNER_ERROR_H_
