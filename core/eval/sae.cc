#include "core/eval/sae.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {

double sae_term(bool success, double angular_error_deg, double dtheta_max_deg) {
  if (!(dtheta_max_deg > 0.0) || !std::isfinite(dtheta_max_deg)) {
    throw std::invalid_argument("sae_term: dtheta_max_deg must be positive and finite, got " +
                                std::to_string(dtheta_max_deg));
  }
  if (!success) return 0.0;
  if (!(angular_error_deg >= 0.0) || !std::isfinite(angular_error_deg)) {
    throw std::invalid_argument("sae_term: angular_error_deg must be finite and >= 0, got " +
                                std::to_string(angular_error_deg));
  }
  const double ratio = angular_error_deg / dtheta_max_deg;
  return std::exp(-ratio * ratio);
}

double sae(const std::vector<EpisodeRecord>& records, double dtheta_max_deg) {
  if (records.empty()) throw std::invalid_argument("sae: no episode records");
  double sum = 0.0;
  for (const EpisodeRecord& r : records) {
    sum += sae_term(r.success, r.angular_error_deg, dtheta_max_deg);
  }
  return sum / static_cast<double>(records.size());
}

}  // namespace vlpg
