#include "core/geometry/pose2_format.h"

#include <cstdio>

#include "core/geometry/angle.h"

namespace vlpg {

std::string to_string(const Pose2& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "(%.2f, %.2f, %.0f deg)", p.x, p.y, rad_to_deg(p.theta));
  return buffer;
}

}  // namespace vlpg
