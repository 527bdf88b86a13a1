#include "core/planning/local/mpepc_optimizer_options.h"

#include <cmath>

#include "core/options/option_checks.h"

namespace vlpg {
namespace {

bool is_global(nlopt::algorithm a) {
  switch (a) {
    case nlopt::GN_DIRECT:
    case nlopt::GN_DIRECT_L:
    case nlopt::GN_DIRECT_L_RAND:
    case nlopt::GN_DIRECT_NOSCAL:
    case nlopt::GN_DIRECT_L_NOSCAL:
    case nlopt::GN_ORIG_DIRECT:
    case nlopt::GN_ORIG_DIRECT_L:
    case nlopt::GN_CRS2_LM:
    case nlopt::GN_ISRES:
    case nlopt::GN_ESCH:
      return true;
    default:
      return false;
  }
}

bool is_local(nlopt::algorithm a) {
  switch (a) {
    case nlopt::LN_COBYLA:
    case nlopt::LN_BOBYQA:
    case nlopt::LN_NEWUOA_BOUND:
    case nlopt::LN_NELDERMEAD:
    case nlopt::LN_SBPLX:
    case nlopt::LN_PRAXIS:
      return true;
    default:
      return false;
  }
}

}  // namespace

void MpepcOptimizerOptions::validate() const {
  const OptionChecks checks("MpepcOptimizerOptions");
  checks.require(is_global(global_algorithm), "global_algorithm",
                 static_cast<double>(global_algorithm), "a bounded derivative-free GN_ method");
  checks.require(is_local(local_algorithm), "local_algorithm", static_cast<double>(local_algorithm),
                 "a bounded derivative-free LN_ method");
  checks.require(global_max_evaluations > 0, "global_max_evaluations", global_max_evaluations,
                 "positive");
  checks.require(local_max_evaluations > 0, "local_max_evaluations", local_max_evaluations,
                 "positive");
  checks.positive(time_budget_s, "time_budget_s");
  checks.require(global_time_fraction > 0.0 && global_time_fraction <= 1.0, "global_time_fraction",
                 global_time_fraction, "in (0, 1]");
  checks.require(local_initial_step > 0.0 && local_initial_step <= 1.0, "local_initial_step",
                 local_initial_step, "in (0, 1]");
  checks.positive(local_xtol_rel, "local_xtol_rel");
  checks.positive(r_min_m, "r_min_m");
  checks.require(std::isfinite(r_max_m) && r_max_m > r_min_m, "r_max_m", r_max_m,
                 "finite and above r_min_m");
  checks.require(theta_max_rad > 0.0 && theta_max_rad <= kPi, "theta_max_rad", theta_max_rad,
                 "in (0, pi]");
  checks.require(delta_max_rad > 0.0 && delta_max_rad <= kPi, "delta_max_rad", delta_max_rad,
                 "in (0, pi]");
}

}  // namespace vlpg
