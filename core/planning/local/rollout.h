#ifndef VLPG_CORE_PLANNING_LOCAL_ROLLOUT_H_
#define VLPG_CORE_PLANNING_LOCAL_ROLLOUT_H_

#include <cstddef>

#include "core/geometry/pose2.h"
#include "core/planning/local/graceful_control_options.h"
#include "core/planning/local/rollout_options.h"
#include "core/planning/trajectory.h"
#include "core/planning/unicycle_limits.h"
#include "core/planning/unicycle_state.h"

namespace vlpg {

// Simulates the closed loop of the graceful control law towards 'target' (map frame) with speed
// bound 'v_max_mps' from 'start', each command limited by 'limits', and writes the
// options.steps() + 1 samples into 'trajectory' (resized, so that its storage is reused).
void rollout(const UnicycleState& start, const Pose2& target, double v_max_mps,
             const GracefulControlOptions& control, const UnicycleLimits& limits,
             const RolloutOptions& options, Trajectory* trajectory);

// Returns the index of the first sample of segment 'segment' of a rollout with 'steps' periods
// split into 'segments' segments; segment i spans samples [boundary(i), boundary(i + 1)].
std::size_t segment_boundary(std::size_t steps, int segments, int segment);

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_ROLLOUT_H_
