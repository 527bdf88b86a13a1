#include "core/planning/unicycle_limits.h"

#include "core/options/option_checks.h"

namespace vlpg {

void UnicycleLimits::validate() const {
  const OptionChecks checks("UnicycleLimits");
  checks.positive(v_max_mps, "v_max_mps");
  checks.positive(w_max_radps, "w_max_radps");
  checks.positive(a_max_mps2, "a_max_mps2");
  checks.positive(alpha_max_radps2, "alpha_max_radps2");
  checks.positive(radius_m, "radius_m");
}

}  // namespace vlpg
