#include "core/planning/local/action_cost.h"

namespace vlpg {

double action_cost(const Trajectory& trajectory, std::size_t begin, std::size_t end,
                   const ActionCostOptions& options) {
  double cost = 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    const TrajectorySample& s = trajectory[k];
    const double dt = trajectory[k + 1].t_s - s.t_s;
    cost += (options.v_weight * s.v_mps * s.v_mps + options.w_weight * s.w_radps * s.w_radps) * dt;
  }
  return cost;
}

}  // namespace vlpg
