#include "core/sim/column_camera_options.h"

#include <cmath>

#include "core/options/option_checks.h"

namespace vlpg {

void ColumnCameraOptions::validate() const {
  const OptionChecks checks("ColumnCameraOptions");
  checks.positive(wall_height_m, "wall_height_m");
  checks.positive(near_clip_m, "near_clip_m");
  checks.non_negative(footprint_margin_m, "footprint_margin_m");
  checks.non_negative(min_blocking_height_m, "min_blocking_height_m");
}

}  // namespace vlpg
