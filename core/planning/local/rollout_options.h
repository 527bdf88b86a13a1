#ifndef VLPG_CORE_PLANNING_LOCAL_ROLLOUT_OPTIONS_H_
#define VLPG_CORE_PLANNING_LOCAL_ROLLOUT_OPTIONS_H_

#include <cstddef>

namespace vlpg {

// How a candidate trajectory is simulated and split for the cost of paper Sec. II-D.
struct RolloutOptions {
  double dt_s = 0.1;       // Control period of the rollout, s.
  double horizon_s = 4.0;  // Length of a rollout, s; a whole number of periods.
  int segments = 4;        // N, the segments of the cost sum (paper Sec. II-D), 1.

  // Number of control periods in the horizon.
  std::size_t steps() const;
  // Throws std::invalid_argument naming the field when dt_s or horizon_s is not positive and
  // finite, the horizon is not a whole number of periods, or segments is not in [1, steps()].
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_ROLLOUT_OPTIONS_H_
