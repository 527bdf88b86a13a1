#include "core/sim/world_rasterizer_options.h"

#include <cmath>

#include "core/options/option_checks.h"

namespace vlpg {

void WorldRasterOptions::validate() const {
  const OptionChecks checks("WorldRasterOptions");
  checks.positive(resolution_m, "resolution_m");
  checks.require(std::isfinite(margin_m) && margin_m >= resolution_m, "margin_m", margin_m,
                 ">= resolution_m");
  checks.require(std::isfinite(floor_contact_z_m), "floor_contact_z_m", floor_contact_z_m,
                 "finite");
  checks.non_negative(min_obstacle_height_m, "min_obstacle_height_m");
}

}  // namespace vlpg
