#include "core/perception/detection.h"

#include <cmath>

namespace vlpg {

double box_centre_u(const Detection& detection) {
  return 0.5 * (detection.u_min + detection.u_max + 1);
}

double pixel_error_px(const Detection& detection, int image_width) {
  return std::abs(box_centre_u(detection) - 0.5 * image_width);
}

}  // namespace vlpg
