#ifndef VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_H_
#define VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_H_

#include <optional>
#include <span>

#include "core/map/distance_field.h"
#include "core/planning/local/local_planner_options.h"
#include "core/planning/local/local_planner_result.h"
#include "core/planning/local/progress_term.h"
#include "core/planning/local/progress_to_goal.h"
#include "core/planning/unicycle_state.h"

namespace vlpg {

// The stochastic MPC local planner of the paper (Sec. II-D), after MPEPC (Park, Johnson &
// Kuipers, IROS 2012): each candidate (r, theta, delta, v_max) is a local target pose and speed
// bound, rolled out with the graceful control law under the unicycle limits and scored
// J = sum_i p_s_i J_progress_i + J_action_i + (1 - p_s_i) J_collision. The search seeds with
// the previous cycle's target (re-expressed from the new pose), the active waypoint and a stop,
// runs a global NLopt stage and a local refinement from the best seen, and returns the best
// candidate actually evaluated.
class LocalPlanner {
 public:
  // Throws std::invalid_argument naming the option at fault.
  explicit LocalPlanner(const LocalPlannerOptions& options);

  // Plans one cycle from 'state' in 'field'. J_progress is 'progress' plus every term of
  // 'extra_terms' (e.g. object centering, paper eqs. 5-7), all weighted by p_s_i.
  // Throws StateNotFinite if 'state' holds a NaN or an infinity.
  LocalPlannerResult plan(const UnicycleState& state, const DistanceField& field,
                          const ProgressToGoal& progress,
                          std::span<const ProgressTerm* const> extra_terms = {});

  // Forgets the warm start, e.g. when the goal changes.
  void reset() { previous_.reset(); }

  const LocalPlannerOptions& options() const { return options_; }

 private:
  struct WarmStart {
    Pose2 target;  // Map frame.
    double v_max_mps = 0.0;
  };

  LocalPlannerOptions options_;
  std::optional<WarmStart> previous_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_LOCAL_PLANNER_H_
