#include "core/nav/object_search_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void ObjectSearchOptions::validate() const {
  const OptionChecks checks("ObjectSearchOptions");
  exploration.validate();
  checks.positive(approach_distance_m, "approach_distance_m");
  checks.require(min_round_gain > 0.0 && min_round_gain <= 1.0, "min_round_gain", min_round_gain,
                 "in (0, 1]");
  checks.positive(view_spacing_m, "view_spacing_m");
  checks.positive(view_turn_rad, "view_turn_rad");
}

}  // namespace vlpg
