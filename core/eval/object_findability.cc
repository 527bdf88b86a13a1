#include "core/eval/object_findability.h"

#include <cmath>
#include <sstream>

#include "core/eval/ground_truth.h"
#include "core/geometry/angle.h"
#include "core/options/option_checks.h"
#include "core/sim/object_match.h"

namespace vlpg {
namespace {

// Ring radii: 1 m and beyond first (most views that work are there), then the nearer ones.
std::vector<double> ring_radii(double max_range_m, const FindabilityOptions& o) {
  std::vector<double> near;
  std::vector<double> far;
  for (double r = o.min_range_m; r < max_range_m; r += o.range_step_m) {
    (r < 1.0 ? near : far).push_back(r);
  }
  far.insert(far.end(), near.rbegin(), near.rend());
  return far;
}

}  // namespace

void FindabilityOptions::validate() const {
  const OptionChecks checks("FindabilityOptions");
  checks.positive(min_range_m, "min_range_m");
  checks.positive(range_step_m, "range_step_m");
  checks.require(bearings >= 1, "bearings", bearings, ">= 1");
  checks.require(min_visible_columns >= 1, "min_visible_columns", min_visible_columns, ">= 1");
}

std::optional<Pose2> viewing_pose(const World& world, const ColumnCamera& camera, std::size_t index,
                                  const std::vector<std::uint8_t>& reachable,
                                  const FindabilityOptions& options) {
  options.validate();
  const Eigen::Vector2d centre = object_center(world.objects.at(index));
  const OccupancyGrid& map = world.map;
  for (const double r : ring_radii(camera.model().options().max_range_m, options)) {
    for (int b = 0; b < options.bearings; ++b) {
      const double a = 2.0 * kPi * b / options.bearings;
      const Eigen::Vector2d p = centre + r * Eigen::Vector2d(std::cos(a), std::sin(a));
      const std::optional<CellIndex> cell = map.world_to_cell(p);
      if (!cell || !reachable[static_cast<std::size_t>(map.linear_index(*cell))]) continue;
      const Pose2 pose{p.x(), p.y(), wrap_angle(a + kPi)};
      for (const VisibleObject& seen : camera.render_view(pose).objects) {
        if (seen.object == static_cast<std::int32_t>(index) &&
            seen.columns >= options.min_visible_columns) {
          return pose;
        }
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> unfindable_reason(const World& world, const ColumnCamera& camera,
                                             std::string_view object_phrase,
                                             const std::vector<std::uint8_t>& reachable,
                                             const FindabilityOptions& options) {
  const std::vector<std::int32_t> instances = objects_named_by(world.objects, object_phrase);
  if (instances.empty()) return "the world holds no instance of it";
  for (const std::int32_t i : instances) {
    if (viewing_pose(world, camera, static_cast<std::size_t>(i), reachable, options)) {
      return std::nullopt;
    }
  }
  std::ostringstream reason;
  reason << "no reachable pose within " << camera.model().options().max_range_m
         << " m sees any of its " << instances.size()
         << " instance(s) in >= " << options.min_visible_columns << " image columns (camera at "
         << camera.model().options().height_m << " m)";
  return reason.str();
}

}  // namespace vlpg
