#include "core/search/local_window.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/options/option_checks.h"

namespace vlpg {

void LocalWindowOptions::validate() const {
  const OptionChecks checks("LocalWindowOptions");
  checks.positive(size_m, "size_m");
}

OccupancyGrid extract_local_window(const OccupancyGrid& map, const Eigen::Vector2d& centre,
                                   const LocalWindowOptions& options) {
  options.validate();
  if (!centre.allFinite()) {
    throw std::invalid_argument("extract_local_window: centre is not finite");
  }
  if (map.origin().theta != 0.0) {
    throw std::invalid_argument("extract_local_window: map origin theta = " +
                                std::to_string(map.origin().theta) + " must be 0");
  }
  const int side = std::max(1, static_cast<int>(std::lround(options.size_m / map.resolution())));
  const CellIndex centre_cell = map.world_to_cell_unchecked(centre);
  const CellIndex first{centre_cell.x - side / 2, centre_cell.y - side / 2};
  std::vector<std::int8_t> cells(static_cast<std::size_t>(side) * static_cast<std::size_t>(side),
                                 OccupancyGrid::kUnknown);
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const CellIndex source{first.x + x, first.y + y};
      if (map.in_bounds(source)) {
        cells[static_cast<std::size_t>(y * side + x)] = map.value(source);
      }
    }
  }
  const double res = map.resolution();
  const Pose2 origin{map.origin().x + first.x * res, map.origin().y + first.y * res, 0.0};
  return OccupancyGrid(side, side, res, origin, std::move(cells));
}

}  // namespace vlpg
