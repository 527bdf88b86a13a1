#include "core/options/option_checks.h"

#include <cmath>
#include <stdexcept>

namespace vlpg {

void OptionChecks::require(bool ok, std::string_view field, double value,
                           std::string_view rule) const {
  if (ok) return;
  fail(field, "must be " + std::string(rule) + ", got " + std::to_string(value));
}

void OptionChecks::positive(double value, std::string_view field) const {
  require(std::isfinite(value) && value > 0.0, field, value, "positive and finite");
}

void OptionChecks::non_negative(double value, std::string_view field) const {
  require(std::isfinite(value) && value >= 0.0, field, value, "finite and >= 0");
}

void OptionChecks::probability(double value, std::string_view field) const {
  require(value >= 0.0 && value <= 1.0, field, value, "in [0, 1]");
}

void OptionChecks::fail(std::string_view field, std::string_view message) const {
  throw std::invalid_argument(owner_ + "." + std::string(field) + " " + std::string(message));
}

}  // namespace vlpg
