#include "core/sim/lattice_survey.h"

#include <cmath>

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"

namespace vlpg {
namespace {

bool has_clearance(const OccupancyGrid& map, CellIndex c, int radius_cells) {
  for (int dy = -radius_cells; dy <= radius_cells; ++dy) {
    for (int dx = -radius_cells; dx <= radius_cells; ++dx) {
      if (dx * dx + dy * dy > radius_cells * radius_cells) continue;
      const CellIndex n{c.x + dx, c.y + dy};
      if (!map.in_bounds(n) || !map.is_free(n)) return false;
    }
  }
  return true;
}

}  // namespace

void LatticeSurveyOptions::validate() const {
  const OptionChecks checks("LatticeSurveyOptions");
  checks.require(spacing_m > 0.0, "spacing_m", spacing_m, "> 0");
  checks.require(headings >= 1, "headings", headings, ">= 1");
  checks.require(clearance_m >= 0.0, "clearance_m", clearance_m, ">= 0");
}

std::vector<Pose2> lattice_survey(const OccupancyGrid& map, const LatticeSurveyOptions& options) {
  options.validate();
  const int step = std::max(1, static_cast<int>(std::lround(options.spacing_m / map.resolution())));
  const int radius = static_cast<int>(std::ceil(options.clearance_m / map.resolution()));
  std::vector<Pose2> poses;
  bool forward = true;
  for (int y = step / 2; y < map.height(); y += step) {
    for (int i = 0; i < map.width() / step; ++i) {
      const int x = forward ? step / 2 + i * step : step / 2 + (map.width() / step - 1 - i) * step;
      const CellIndex c{x, y};
      if (!map.in_bounds(c) || !has_clearance(map, c, radius)) continue;
      const Eigen::Vector2d p = map.cell_center(c);
      for (int h = 0; h < options.headings; ++h) {
        poses.push_back({p.x(), p.y(), wrap_angle(2.0 * kPi * h / options.headings)});
      }
    }
    forward = !forward;
  }
  return poses;
}

}  // namespace vlpg
