#ifndef VLPG_CORE_PLANNING_LOCAL_MPEPC_COST_H_
#define VLPG_CORE_PLANNING_LOCAL_MPEPC_COST_H_

#include <span>
#include <vector>

#include "core/planning/local/action_cost_options.h"
#include "core/planning/local/progress_term.h"
#include "core/planning/trajectory.h"

namespace vlpg {

// The expected cost of one trajectory (paper Sec. II-D) and its parts.
struct MpepcCost {
  double total = 0.0;      // J = progress + action + collision.
  double progress = 0.0;   // sum_i p_s_i * (sum of the progress terms of segment i).
  double action = 0.0;     // sum_i J_action_i.
  double collision = 0.0;  // sum_i (1 - p_s_i) * J_collision.
  double survival = 1.0;   // p_s of the last segment.
};

// J = sum_i p_s_i * J_progress_i + J_action_i + (1 - p_s_i) * 'collision_cost', over the
// survival.size() segments of 'trajectory' (see segment_boundary), with J_progress_i the sum of
// 'progress_terms' over segment i and p_s_i = survival[i].
MpepcCost mpepc_cost(const Trajectory& trajectory, const std::vector<double>& survival,
                     std::span<const ProgressTerm* const> progress_terms,
                     const ActionCostOptions& action, double collision_cost);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_MPEPC_COST_H_
