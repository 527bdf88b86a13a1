#ifndef VLPG_CORE_NAV_EXPLORATION_OPTIONS_H_
#define VLPG_CORE_NAV_EXPLORATION_OPTIONS_H_

#include "core/nav/camera_coverage.h"
#include "core/nav/frontier_options.h"
#include "core/nav/goal_navigator_options.h"

namespace vlpg {

// Frontier exploration over a Robot that builds the VLPG (paper Sec. III-A).
struct ExplorationOptions {
  double node_period_s = 0.1;        // A VLPG node is offered this often, robot time, s, > 0.
  double max_robot_time_s = 1800.0;  // Exploration stops after this much robot time, s, > 0.
  double blacklist_radius_m = 0.5;  // Frontiers whose goal is this near a given-up one are skipped.
  double progress_period_s = 5.0;   // on_progress is called this often, robot time, s, > 0.
  FrontierOptions frontier;         // Frontier clusters and their goals.
  // Once no frontier is left, viewpoints that let the camera see the free cells it has not.
  CameraCoverageOptions coverage;
  GoalNavigatorOptions navigation = default_navigation();  // Driving to a frontier's goal.

  // Exploration's navigation: any final heading at 0.25 m, a local planner search of 60 + 30
  // rollouts (a house explored in seconds of wall time), the costmap rebuilt at most once a
  // second, Theta* every 2 s, no planning margin, and a goal given up at once when stuck or
  // when its replan fails (the next frontier is as good).
  static GoalNavigatorOptions default_navigation();
  // Throws std::invalid_argument naming the first field out of range (parts included).
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_EXPLORATION_OPTIONS_H_
