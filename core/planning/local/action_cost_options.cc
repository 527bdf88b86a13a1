#include "core/planning/local/action_cost_options.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

void require_non_negative(double value, const char* field) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("ActionCostOptions.") + field +
                                " must be non-negative and finite, got " + std::to_string(value));
  }
}

}  // namespace

void ActionCostOptions::validate() const {
  require_non_negative(v_weight, "v_weight");
  require_non_negative(w_weight, "w_weight");
}

}  // namespace vlpg
