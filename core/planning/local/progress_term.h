#ifndef VLPG_CORE_PLANNING_LOCAL_PROGRESS_TERM_H_
#define VLPG_CORE_PLANNING_LOCAL_PROGRESS_TERM_H_

#include <cstddef>
#include <string_view>

#include "core/planning/trajectory.h"

namespace vlpg {

// A term of the progress cost of one trajectory segment (paper Sec. II-D: J_progress, which the
// object-centering costs of Sec. IV-A, eqs. 5-7, join). The local planner weighs the sum of the
// terms of segment i by p_s_i, the probability that the trajectory is still collision-free
// there. Lower is better; a negative value rewards the segment.
class ProgressTerm {
 public:
  virtual ~ProgressTerm() = default;

  // Names the term in logs and cost breakdowns.
  virtual std::string_view name() const = 0;
  // Cost of the segment of 'trajectory' from sample 'begin' to sample 'end' (begin < end).
  virtual double segment_cost(const Trajectory& trajectory, std::size_t begin,
                              std::size_t end) const = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_PROGRESS_TERM_H_
