#include "core/planning/local/rollout.h"

#include "core/planning/local/graceful_control.h"
#include "core/planning/unicycle.h"

namespace vlpg {

void rollout(const UnicycleState& start, const Pose2& target, double v_max_mps,
             const GracefulControlOptions& control, const UnicycleLimits& limits,
             const RolloutOptions& options, Trajectory* trajectory) {
  const std::size_t steps = options.steps();
  trajectory->resize(steps + 1);
  UnicycleState state = start;
  for (std::size_t k = 0; k < steps; ++k) {
    const UnicycleCommand desired = graceful_command(state.pose, target, v_max_mps, control);
    const UnicycleCommand command = limit_command(state, desired, limits, options.dt_s);
    (*trajectory)[k] = {static_cast<double>(k) * options.dt_s, state.pose, command.v_mps,
                        command.w_radps};
    state = step_unicycle(state, command, options.dt_s);
  }
  (*trajectory)[steps] = {static_cast<double>(steps) * options.dt_s, state.pose, state.v_mps,
                          state.w_radps};
}

std::size_t segment_boundary(std::size_t steps, int segments, int segment) {
  return steps * static_cast<std::size_t>(segment) / static_cast<std::size_t>(segments);
}

}  // namespace vlpg
