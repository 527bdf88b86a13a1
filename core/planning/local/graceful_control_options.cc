#include "core/planning/local/graceful_control_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("GracefulControlOptions.") + field +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

}  // namespace

void GracefulControlOptions::validate() const {
  require_positive(k1, "k1");
  require_positive(k2, "k2");
  require_positive(beta, "beta");
  require_positive(lambda, "lambda");
  require_positive(approach_gain_per_s, "approach_gain_per_s");
  require_positive(arrival_radius_m, "arrival_radius_m");
}

}  // namespace vlpg
