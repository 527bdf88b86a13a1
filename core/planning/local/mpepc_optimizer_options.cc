#include "core/planning/local/mpepc_optimizer_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

void require(bool ok, const char* field, const std::string& requirement, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("MpepcOptimizerOptions.") + field + " must be " +
                                requirement + ", got " + std::to_string(value));
  }
}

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
  require(is_global(global_algorithm), "global_algorithm", "a bounded derivative-free GN_ method",
          static_cast<double>(global_algorithm));
  require(is_local(local_algorithm), "local_algorithm", "a bounded derivative-free LN_ method",
          static_cast<double>(local_algorithm));
  require(global_max_evaluations > 0, "global_max_evaluations", "positive", global_max_evaluations);
  require(local_max_evaluations > 0, "local_max_evaluations", "positive", local_max_evaluations);
  require(std::isfinite(time_budget_s) && time_budget_s > 0.0, "time_budget_s",
          "positive and finite", time_budget_s);
  require(global_time_fraction > 0.0 && global_time_fraction <= 1.0, "global_time_fraction",
          "in (0, 1]", global_time_fraction);
  require(local_initial_step > 0.0 && local_initial_step <= 1.0, "local_initial_step", "in (0, 1]",
          local_initial_step);
  require(std::isfinite(local_xtol_rel) && local_xtol_rel > 0.0, "local_xtol_rel",
          "positive and finite", local_xtol_rel);
  require(std::isfinite(r_min_m) && r_min_m > 0.0, "r_min_m", "positive and finite", r_min_m);
  require(std::isfinite(r_max_m) && r_max_m > r_min_m, "r_max_m", "finite and above r_min_m",
          r_max_m);
  require(theta_max_rad > 0.0 && theta_max_rad <= kPi, "theta_max_rad", "in (0, pi]",
          theta_max_rad);
  require(delta_max_rad > 0.0 && delta_max_rad <= kPi, "delta_max_rad", "in (0, pi]",
          delta_max_rad);
}

}  // namespace vlpg
