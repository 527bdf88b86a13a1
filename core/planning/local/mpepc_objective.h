#ifndef VLPG_CORE_PLANNING_LOCAL_MPEPC_OBJECTIVE_H_
#define VLPG_CORE_PLANNING_LOCAL_MPEPC_OBJECTIVE_H_

#include <array>
#include <limits>
#include <span>
#include <vector>

#include "core/map/distance_field.h"
#include "core/planning/local/local_planner_options.h"
#include "core/planning/local/mpepc_cost.h"
#include "core/planning/local/progress_term.h"
#include "core/planning/trajectory.h"
#include "core/planning/unicycle_state.h"

namespace vlpg {

// MPEPC's decision vector: the local target in egocentric polar coordinates and the speed bound.
using MpepcDecision = std::array<double, 4>;  // (r m, theta rad, delta rad, v_max m/s).

// The objective of one planning cycle: rolls a decision out from 'start', scores it with the
// expected cost, and keeps the best candidate actually evaluated with its trajectory, so that
// the optimizers' own return values need not be trusted. Holds references to its arguments.
class MpepcObjective {
 public:
  MpepcObjective(const UnicycleState& start, const DistanceField& field,
                 std::span<const ProgressTerm* const> progress_terms,
                 const LocalPlannerOptions& options);

  // Returns J of 'x' and records it if it is the best so far.
  double evaluate(const MpepcDecision& x);

  int evaluations() const { return evaluations_; }
  bool has_best() const { return evaluations_ > 0; }
  const MpepcDecision& best_decision() const { return best_decision_; }
  const MpepcCost& best_cost() const { return best_cost_; }
  const Trajectory& best_trajectory() const { return best_trajectory_; }

 private:
  const UnicycleState& start_;
  const DistanceField& field_;
  std::span<const ProgressTerm* const> progress_terms_;
  const LocalPlannerOptions& options_;
  Trajectory scratch_;
  std::vector<double> survival_;
  Trajectory best_trajectory_;
  MpepcDecision best_decision_{};
  MpepcCost best_cost_{std::numeric_limits<double>::infinity()};
  int evaluations_ = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_MPEPC_OBJECTIVE_H_
