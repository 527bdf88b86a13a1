#include "core/sim/sim_encoder_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void SimEncoderOptions::validate() const {
  const OptionChecks checks("SimEncoderOptions");
  space.validate();
  checks.non_negative(room_weight, "room_weight");
  checks.non_negative(wall_weight, "wall_weight");
  checks.require(share_exponent > 0.0 && share_exponent <= 1.0, "share_exponent", share_exponent,
                 "in (0, 1]");
  checks.non_negative(view_noise, "view_noise");
}

}  // namespace vlpg
