#include "core/sim/exploration_map.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/geometry/angle.h"

namespace vlpg {
namespace {

constexpr int kSectors = 4;  // 360 degrees as four 90-degree sectors (FovRasterizer: hfov < pi).
constexpr double kSectorOverlapRad = deg_to_rad(2.0);  // So no cell falls between two sectors.

FovOptions sector_options(double range_m) {
  if (!std::isfinite(range_m) || range_m <= 0.0) {
    throw std::invalid_argument("ExplorationMap range_m must be positive and finite, got " +
                                std::to_string(range_m));
  }
  FovOptions options;
  options.hfov_rad = 2.0 * kPi / kSectors + kSectorOverlapRad;
  options.max_range_m = range_m;
  options.unknown_blocks = true;
  return options;
}

}  // namespace

ExplorationMap::ExplorationMap(const OccupancyGrid& truth, double range_m)
    : truth_(truth),
      known_(OccupancyGrid::filled(truth.width(), truth.height(), truth.resolution(),
                                   truth.origin(), OccupancyGrid::kUnknown)),
      rasterizer_(truth, sector_options(range_m)) {}

std::int64_t ExplorationMap::observe(const Pose2& pose) {
  std::int64_t newly_known = 0;
  for (int s = 0; s < kSectors; ++s) {
    const Pose2 sector{pose.x, pose.y, wrap_angle(pose.theta + s * 2.0 * kPi / kSectors)};
    rasterizer_.rasterize(sector, seen_);
    for (const std::int32_t i : seen_) {
      const CellIndex c = known_.cell_of_index(i);
      if (!known_.is_unknown(c)) continue;
      const std::int8_t value = truth_.value(c);
      if (value == OccupancyGrid::kUnknown) continue;
      known_.set_value(c, value);
      ++newly_known;
      if (known_.is_free(c)) ++free_cells_;
    }
  }
  return newly_known;
}

}  // namespace vlpg
