#ifndef VLPG_CORE_PLANNING_LOCAL_PROGRESS_TO_GOAL_OPTIONS_H_
#define VLPG_CORE_PLANNING_LOCAL_PROGRESS_TO_GOAL_OPTIONS_H_

namespace vlpg {

// The navigation distance behind J_progress (paper Sec. II-D).
struct ProgressToGoalOptions {
  double heading_weight_m_per_rad = 0.25;   // Metres a heading error at the goal is worth, m/rad.
  double alignment_weight_m_per_rad = 0.3;  // Metres a heading away from the waypoint's bearing is
                                            // worth, outside heading_radius_m of the goal, m/rad.
  double lateral_weight = 0.5;  // Cost per metre off the goal's heading line near the goal, so that
                                // it is approached head-on, 1.
  double heading_radius_m = 1.5;  // The heading term fades out linearly up to this distance, m.
  double weight = 1.0;            // Scale of the term against J_action and J_collision, 1.

  // Throws std::invalid_argument naming the field that is not positive and finite, or
  // heading_radius_m when it is not above pi * heading_weight_m_per_rad + lateral_weight
  // (then moving away from the goal could lower the navigation distance).
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_PROGRESS_TO_GOAL_OPTIONS_H_
