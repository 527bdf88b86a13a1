#ifndef VLPG_CORE_MAP_MAP_LIMITS_H_
#define VLPG_CORE_MAP_MAP_LIMITS_H_

#include <cstdint>
#include <optional>
#include <string>

#include "core/geometry/pose2.h"

namespace vlpg {

// The geometry a map must have to be a floor plan a household robot can use. Outside these a
// map is a corrupt header or a unit mistake: its cells-to-metres arithmetic overflows or loses
// all precision (resolution 1e-300, origin 1e300), or it is no building (20000 x 1 cells). The
// same limits hold for every map that enters the service: PUT /api/v1/map, a robot's "map"
// message and map_server files.
struct MapLimits {
  double min_resolution_m = 1e-3;  // Metres per cell, >= this: 1 mm, finer than any lidar map.
  double max_resolution_m = 10.0;  // Metres per cell, <= this: coarser holds no room.
  double max_abs_origin_m = 1e6;   // |origin.x|, |origin.y| <= this, m.
  // |origin.theta| <= this, rad: one turn either way (map_server writes [-pi, pi]).
  double max_abs_theta_rad = 6.283185307179586;
  int max_side_cells = 20000;  // Cells per side, >= 1 and <= this.
  // width * height <= this: the planners keep several bytes per cell (64 Mi cells ~ 1 GB).
  std::int64_t max_cells = std::int64_t{1} << 26;
  int max_aspect_ratio = 100;  // Longer side / shorter side <= this.
};

// A map outside MapLimits: 'field' is the value at fault ("width", "height", "resolution",
// "origin.x", "origin.y", "origin.theta") and 'message' names the value and the accepted range.
struct MapLimitViolation {
  std::string field;
  std::string message;
};

// The first of 'width', 'height' (cells), 'resolution_m' and 'origin' outside 'limits', or
// nullopt when the map is within them. NaN and infinities are outside every range.
std::optional<MapLimitViolation> check_map_limits(int width, int height, double resolution_m,
                                                  const Pose2& origin,
                                                  const MapLimits& limits = {});

}  // namespace vlpg

#endif  // VLPG_CORE_MAP_MAP_LIMITS_H_
