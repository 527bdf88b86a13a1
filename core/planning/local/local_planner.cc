#include "core/planning/local/local_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlopt.hpp>
#include <vector>

#include "core/planning/local/graceful_control.h"
#include "core/planning/local/local_planner_error.h"
#include "core/planning/local/mpepc_objective.h"

namespace vlpg {
namespace {

using Clock = std::chrono::steady_clock;

struct Bounds {
  std::vector<double> lower;
  std::vector<double> upper;
};

Bounds decision_bounds(const LocalPlannerOptions& options) {
  const MpepcOptimizerOptions& o = options.optimizer;
  return {{o.r_min_m, -o.theta_max_rad, -o.delta_max_rad, 0.0},
          {o.r_max_m, o.theta_max_rad, o.delta_max_rad, options.limits.v_max_mps}};
}

// The decision that aims at 'target' (map frame) from 'robot', clamped into 'bounds'.
MpepcDecision decision_towards(const Pose2& robot, const Pose2& target, double v_max_mps,
                               const Bounds& bounds) {
  const EgocentricTarget e = to_egocentric(robot, target);
  MpepcDecision x{e.r_m, e.theta_rad, e.delta_rad, v_max_mps};
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = std::clamp(x[i], bounds.lower[i], bounds.upper[i]);
  return x;
}

double nlopt_objective(unsigned n, const double* x, double* /*grad*/, void* data) {
  MpepcDecision d{};
  std::copy(x, x + std::min<std::size_t>(n, d.size()), d.begin());
  return static_cast<MpepcObjective*>(data)->evaluate(d);
}

// Runs 'algorithm' from 'start' within 'max_evaluations' and 'max_time_s'; a 'refinement' (the
// local stage) starts with steps of local_initial_step and stops at local_xtol_rel. The objective
// keeps the best candidate, so neither the optimizer's returned point nor a round-off stall
// carries information that would be lost here.
void run_stage(nlopt::algorithm algorithm, bool refinement, const Bounds& bounds,
               const MpepcDecision& start, int max_evaluations, double max_time_s,
               const MpepcOptimizerOptions& options, MpepcObjective* objective) {
  if (max_time_s <= 0.0) return;
  nlopt::opt opt(algorithm, static_cast<unsigned>(start.size()));
  opt.set_lower_bounds(bounds.lower);
  opt.set_upper_bounds(bounds.upper);
  opt.set_min_objective(nlopt_objective, objective);
  opt.set_maxeval(max_evaluations);
  opt.set_maxtime(max_time_s);
  if (refinement) {
    std::vector<double> step(start.size());
    for (std::size_t i = 0; i < step.size(); ++i) {
      step[i] = options.local_initial_step * (bounds.upper[i] - bounds.lower[i]);
    }
    opt.set_initial_step(step);
    opt.set_xtol_rel(options.local_xtol_rel);
  }
  std::vector<double> x(start.begin(), start.end());
  double value = 0.0;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    // The search stalled on round-off; the best candidate evaluated is kept anyway. Other
    // failures (a progress term that threw surfaces as nlopt's generic failure) propagate.
  }
}

double seconds_left(Clock::time_point deadline) {
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

}  // namespace

LocalPlanner::LocalPlanner(const LocalPlannerOptions& options) : options_(options) {
  options_.validate();
}

LocalPlannerResult LocalPlanner::plan(const UnicycleState& state, const DistanceField& field,
                                      const ProgressToGoal& progress,
                                      std::span<const ProgressTerm* const> extra_terms) {
  if (!state.pose.is_finite() || !std::isfinite(state.v_mps) || !std::isfinite(state.w_radps)) {
    throw StateNotFinite(state);
  }
  const MpepcOptimizerOptions& o = options_.optimizer;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(o.time_budget_s));
  std::vector<const ProgressTerm*> terms{&progress};
  terms.insert(terms.end(), extra_terms.begin(), extra_terms.end());
  MpepcObjective objective(state, field, terms, options_);
  const Bounds bounds = decision_bounds(options_);
  const double v_max = options_.limits.v_max_mps;

  // Seeds: the waypoint being followed, a stop, and last cycle's target from the new pose.
  objective.evaluate(decision_towards(state.pose, progress.lookahead(), v_max, bounds));
  objective.evaluate(decision_towards(state.pose, progress.lookahead(), 0.0, bounds));
  if (previous_) {
    objective.evaluate(
        decision_towards(state.pose, previous_->target, previous_->v_max_mps, bounds));
  }
  const double global_time = o.time_budget_s * o.global_time_fraction;
  run_stage(o.global_algorithm, /*refinement=*/false, bounds, objective.best_decision(),
            o.global_max_evaluations, std::min(global_time, seconds_left(deadline)), o, &objective);
  run_stage(o.local_algorithm, /*refinement=*/true, bounds, objective.best_decision(),
            o.local_max_evaluations, seconds_left(deadline), o, &objective);

  const MpepcDecision& x = objective.best_decision();
  LocalPlannerResult plan;
  plan.trajectory = objective.best_trajectory();
  plan.command = {plan.trajectory.front().v_mps, plan.trajectory.front().w_radps};
  plan.egocentric = {x[0], x[1], x[2]};
  plan.target = from_egocentric(state.pose, plan.egocentric);
  plan.v_max_mps = x[3];
  plan.cost = objective.best_cost();
  plan.evaluations = objective.evaluations();
  previous_ = WarmStart{plan.target, plan.v_max_mps};
  return plan;
}

}  // namespace vlpg
