#include "core/planning/local/collision_probability.h"

#include <cmath>
#include <numbers>

#include "core/planning/local/rollout.h"

namespace vlpg {
namespace {

// Clearances beyond this many standard deviations collide with probability < 1e-9, skipped.
constexpr double kNegligibleSigmas = 6.0;

}  // namespace

double collision_probability(double clearance_m, double sigma_m) {
  return 0.5 * std::erfc(clearance_m / (sigma_m * std::numbers::sqrt2));
}

void segment_survival(const Trajectory& trajectory, const DistanceField& field, double radius_m,
                      const CollisionProbabilityOptions& options, int segments,
                      std::vector<double>* survival) {
  survival->assign(static_cast<std::size_t>(segments), 1.0);
  const std::size_t steps = trajectory.size() - 1;
  const double negligible = kNegligibleSigmas * options.pose_sigma_m;
  double alive = 1.0;
  std::size_t k = 1;
  for (int i = 0; i < segments; ++i) {
    const std::size_t end = segment_boundary(steps, segments, i + 1);
    for (; k <= end; ++k) {
      const double clearance = field.interpolate(trajectory[k].pose.translation()) - radius_m;
      if (clearance > negligible) continue;
      alive *= 1.0 - collision_probability(clearance, options.pose_sigma_m);
    }
    (*survival)[static_cast<std::size_t>(i)] = alive;
  }
}

}  // namespace vlpg
