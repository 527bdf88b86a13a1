#include "core/planning/local/rollout_options.h"

#include <cmath>
#include <string>

#include "core/options/option_checks.h"

namespace vlpg {
namespace {

// Slack when checking that the horizon is a whole number of periods, in periods.
constexpr double kWholePeriodSlack = 1e-6;

}  // namespace

std::size_t RolloutOptions::steps() const {
  return static_cast<std::size_t>(std::llround(horizon_s / dt_s));
}

void RolloutOptions::validate() const {
  const OptionChecks checks("RolloutOptions");
  checks.positive(dt_s, "dt_s");
  const double periods = horizon_s / dt_s;
  checks.require(std::isfinite(horizon_s) && horizon_s >= dt_s &&
                     std::abs(periods - std::round(periods)) <= kWholePeriodSlack,
                 "horizon_s", horizon_s, "a positive whole number of periods dt_s");
  checks.require(segments >= 1 && static_cast<std::size_t>(segments) <= steps(), "segments",
                 segments, "in [1, " + std::to_string(steps()) + "]");
}

}  // namespace vlpg
