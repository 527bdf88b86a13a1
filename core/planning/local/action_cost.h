#ifndef VLPG_CORE_PLANNING_LOCAL_ACTION_COST_H_
#define VLPG_CORE_PLANNING_LOCAL_ACTION_COST_H_

#include <cstddef>

#include "core/planning/local/action_cost_options.h"
#include "core/planning/trajectory.h"

namespace vlpg {

// J_action of the segment of 'trajectory' from sample 'begin' to sample 'end' (begin < end):
// the sum over its periods of (v_weight v^2 + w_weight w^2) times the period length.
double action_cost(const Trajectory& trajectory, std::size_t begin, std::size_t end,
                   const ActionCostOptions& options);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_ACTION_COST_H_
