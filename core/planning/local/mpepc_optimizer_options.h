#ifndef VLPG_CORE_PLANNING_LOCAL_MPEPC_OPTIMIZER_OPTIONS_H_
#define VLPG_CORE_PLANNING_LOCAL_MPEPC_OPTIMIZER_OPTIONS_H_

#include <nlopt.hpp>

#include "core/geometry/angle.h"

namespace vlpg {

// The search over MPEPC's decision vector (r, theta, delta, v_max) (Park et al. IROS 2012): a
// global NLopt stage, then a local refinement from the best candidate seen, within a budget.
struct MpepcOptimizerOptions {
  nlopt::algorithm global_algorithm = nlopt::GN_DIRECT_L;  // A derivative-free global GN_* method.
  nlopt::algorithm local_algorithm = nlopt::LN_COBYLA;     // A derivative-free local LN_* method.
  int global_max_evaluations = 250;                        // Rollouts of the global stage, 1.
  int local_max_evaluations = 150;                         // Rollouts of the local stage, 1.
  double time_budget_s = 0.008;       // Wall time of both stages together per cycle, s.
  double global_time_fraction = 0.6;  // Share of the time budget the global stage may use, 1.
  double local_initial_step =
      0.1;  // Local stage's first step, as a fraction of each bound's width, 1.
  double local_xtol_rel = 1e-3;  // Local stage stops when x moves less than this, relative, 1.
  double r_min_m = 0.05;         // Nearest local target, m.
  double r_max_m = 3.0;          // Farthest local target, m.
  double theta_max_rad = kPi;    // Bound on the target orientation from the line of sight, rad.
  double delta_max_rad = kPi;    // Bound on the robot heading from the line of sight, rad.

  // Throws std::invalid_argument naming the first field out of range: an algorithm that is not
  // a derivative-free global (GN_) or local (LN_) one, a non-positive count, budget or step,
  // a fraction outside (0, 1], 0 < r_min_m < r_max_m, angles in (0, pi].
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PLANNING_LOCAL_MPEPC_OPTIMIZER_OPTIONS_H_
