#ifndef VLPG_CORE_PLANNING_LOCAL_ACTION_COST_OPTIONS_H_
#define VLPG_CORE_PLANNING_LOCAL_ACTION_COST_OPTIONS_H_

namespace vlpg {

// Weights of J_action = integral of (v_weight v^2 + w_weight w^2) dt (paper Sec. II-D), which
// keeps trajectories smooth by charging for large control inputs.
struct ActionCostOptions {
  double v_weight = 0.1;   // Cost per (m/s)^2 of linear velocity per second, s/m^2 (cost in m).
  double w_weight = 0.05;  // Cost per (rad/s)^2 of turn rate per second, m s/rad^2 (cost in m).

  // Throws std::invalid_argument naming the field that is negative or not finite.
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_ACTION_COST_OPTIONS_H_
