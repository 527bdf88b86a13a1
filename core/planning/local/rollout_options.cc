#include "core/planning/local/rollout_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

// Slack when checking that the horizon is a whole number of periods, in periods.
constexpr double kWholePeriodSlack = 1e-6;

}  // namespace

std::size_t RolloutOptions::steps() const {
  return static_cast<std::size_t>(std::llround(horizon_s / dt_s));
}

void RolloutOptions::validate() const {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument("RolloutOptions.dt_s must be positive and finite, got " +
                                std::to_string(dt_s));
  }
  const double periods = horizon_s / dt_s;
  if (!std::isfinite(horizon_s) || horizon_s < dt_s ||
      std::abs(periods - std::round(periods)) > kWholePeriodSlack) {
    throw std::invalid_argument(
        "RolloutOptions.horizon_s must be a positive whole number of periods dt_s, got " +
        std::to_string(horizon_s));
  }
  if (segments < 1 || static_cast<std::size_t>(segments) > steps()) {
    throw std::invalid_argument("RolloutOptions.segments must be in [1, " +
                                std::to_string(steps()) + "], got " + std::to_string(segments));
  }
}

}  // namespace vlpg
