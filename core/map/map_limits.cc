#include "core/map/map_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vlpg {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// False for NaN as well: every comparison with it fails.
bool within(double v, double lo, double hi) { return v >= lo && v <= hi; }

std::optional<MapLimitViolation> outside(std::string field, double v, double lo, double hi,
                                         const char* unit) {
  if (within(v, lo, hi)) return std::nullopt;
  return MapLimitViolation{field, field + " " + number(v) + " is outside the accepted [" +
                                      number(lo) + ", " + number(hi) + "] " + unit};
}

}  // namespace

std::optional<MapLimitViolation> check_map_limits(int width, int height, double resolution_m,
                                                  const Pose2& origin, const MapLimits& limits) {
  const double side = limits.max_side_cells;
  if (auto v = outside("width", width, 1, side, "cells")) return v;
  if (auto v = outside("height", height, 1, side, "cells")) return v;
  const std::int64_t cells = std::int64_t{width} * height;
  if (cells > limits.max_cells) {
    return MapLimitViolation{"width", std::to_string(width) + " x " + std::to_string(height) +
                                          " cells exceed the accepted " +
                                          std::to_string(limits.max_cells) + " cells"};
  }
  const int longer = std::max(width, height);
  const int shorter = std::min(width, height);
  if (longer > std::int64_t{limits.max_aspect_ratio} * shorter) {
    return MapLimitViolation{width < height ? "width" : "height",
                             std::to_string(width) + " x " + std::to_string(height) +
                                 " cells: the longer side exceeds the accepted " +
                                 std::to_string(limits.max_aspect_ratio) + " times the shorter"};
  }
  if (auto v = outside("resolution", resolution_m, limits.min_resolution_m, limits.max_resolution_m,
                       "m per cell")) {
    return v;
  }
  const double o = limits.max_abs_origin_m;
  if (auto v = outside("origin.x", origin.x, -o, o, "m")) return v;
  if (auto v = outside("origin.y", origin.y, -o, o, "m")) return v;
  const double t = limits.max_abs_theta_rad;
  return outside("origin.theta", origin.theta, -t, t, "rad");
}

}  // namespace vlpg
