#include "core/planning/local/mpepc_objective.h"

#include <cmath>
#include <utility>

#include "core/planning/local/collision_probability.h"
#include "core/planning/local/graceful_control.h"
#include "core/planning/local/rollout.h"

namespace vlpg {

MpepcObjective::MpepcObjective(const UnicycleState& start, const DistanceField& field,
                               std::span<const ProgressTerm* const> progress_terms,
                               const LocalPlannerOptions& options)
    : start_(start), field_(field), progress_terms_(progress_terms), options_(options) {}

double MpepcObjective::evaluate(const MpepcDecision& x) {
  ++evaluations_;
  const Pose2 target = from_egocentric(start_.pose, {x[0], x[1], x[2]});
  rollout(start_, target, x[3], options_.control, options_.limits, options_.rollout, &scratch_);
  segment_survival(scratch_, field_, options_.limits.radius_m, options_.collision,
                   options_.rollout.segments, &survival_);
  const MpepcCost cost =
      mpepc_cost(scratch_, survival_, progress_terms_, options_.action, options_.collision_cost);
  // A NaN from a broken term must never win; it is scored as the worst possible candidate.
  const double total =
      std::isnan(cost.total) ? std::numeric_limits<double>::infinity() : cost.total;
  if (total < best_cost_.total || best_trajectory_.empty()) {
    best_cost_ = cost;
    best_cost_.total = total;
    best_decision_ = x;
    std::swap(best_trajectory_, scratch_);
  }
  return total;
}

}  // namespace vlpg
