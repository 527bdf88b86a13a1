#include "core/search/probability_map.h"

#include <algorithm>
#include <string>

#include "core/options/option_checks.h"

namespace vlpg {

void ProbabilityMapOptions::validate() const {
  const OptionChecks checks("ProbabilityMapOptions");
  checks.probability(p_nl_occupied, "p_nl_occupied");
  checks.probability(p_nl_free, "p_nl_free");
  checks.require(p_l_star > 0.0f && p_l_star <= 1.0f, "p_l_star", p_l_star, "in (0, 1]");
  checks.probability(miss_decay, "miss_decay");
}

ProbabilityMap::ProbabilityMap(const OccupancyGrid& window, const ProbabilityMapOptions& options)
    : width_(window.width()), height_(window.height()), options_(options) {
  options_.validate();
  const std::size_t n = window.data().size();
  p_nl_.resize(n);
  occupied_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool occupied = window.data()[i] >= OccupancyGrid::kOccupiedThreshold;
    occupied_[i] = occupied ? 1 : 0;
    p_nl_[i] = occupied ? options_.p_nl_occupied : options_.p_nl_free;
  }
}

void ProbabilityMap::check(std::int32_t index) const {
  if (index < 0 || static_cast<std::size_t>(index) >= p_nl_.size()) {
    throw std::out_of_range("ProbabilityMap: cell index " + std::to_string(index) +
                            " outside [0, " + std::to_string(p_nl_.size()) + ")");
  }
}

void ProbabilityMap::add_cluster_viewpoint(std::span<const std::int32_t> fov_cells) {
  const float keep = 1.0f - options_.p_l_star;
  for (const std::int32_t i : fov_cells) {
    check(i);
    const auto k = static_cast<std::size_t>(i);
    if (!occupied_[k]) p_nl_[k] *= keep;
  }
}

void ProbabilityMap::decay_seen(std::span<const std::int32_t> fov_cells) {
  for (const std::int32_t i : fov_cells) {
    check(i);
    const auto k = static_cast<std::size_t>(i);
    if (!occupied_[k]) p_nl_[k] = 1.0f - options_.miss_decay * (1.0f - p_nl_[k]);
  }
}

std::vector<double> ProbabilityMap::raised_mass() const {
  // Only the mass the cluster added counts: the uniform prior would spread it everywhere.
  const double baseline = 1.0 - double{options_.p_nl_free};
  std::vector<double> mass(p_nl_.size());
  for (std::size_t i = 0; i < p_nl_.size(); ++i) {
    mass[i] = std::max(0.0, 1.0 - double{p_nl_[i]} - baseline);
  }
  return mass;
}

}  // namespace vlpg
