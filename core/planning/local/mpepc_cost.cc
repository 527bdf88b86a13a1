#include "core/planning/local/mpepc_cost.h"

#include "core/planning/local/action_cost.h"
#include "core/planning/local/rollout.h"

namespace vlpg {

MpepcCost mpepc_cost(const Trajectory& trajectory, const std::vector<double>& survival,
                     std::span<const ProgressTerm* const> progress_terms,
                     const ActionCostOptions& action, double collision_cost) {
  MpepcCost cost;
  const std::size_t steps = trajectory.size() - 1;
  const int segments = static_cast<int>(survival.size());
  for (int i = 0; i < segments; ++i) {
    const std::size_t begin = segment_boundary(steps, segments, i);
    const std::size_t end = segment_boundary(steps, segments, i + 1);
    const double p_s = survival[static_cast<std::size_t>(i)];
    double progress = 0.0;
    for (const ProgressTerm* term : progress_terms) {
      progress += term->segment_cost(trajectory, begin, end);
    }
    cost.progress += p_s * progress;
    cost.action += action_cost(trajectory, begin, end, action);
    cost.collision += (1.0 - p_s) * collision_cost;
  }
  cost.survival = survival.empty() ? 1.0 : survival.back();
  cost.total = cost.progress + cost.action + cost.collision;
  return cost;
}

}  // namespace vlpg
