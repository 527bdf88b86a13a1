#include "core/planning/local/graceful_control_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void GracefulControlOptions::validate() const {
  const OptionChecks checks("GracefulControlOptions");
  checks.positive(k1, "k1");
  checks.positive(k2, "k2");
  checks.positive(beta, "beta");
  checks.positive(lambda, "lambda");
  checks.positive(approach_gain_per_s, "approach_gain_per_s");
  checks.positive(arrival_radius_m, "arrival_radius_m");
}

}  // namespace vlpg
