#include "core/nav/object_search_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void ObjectSearchOptions::validate() const {
  const OptionChecks checks("ObjectSearchOptions");
  exploration.validate();
  checks.positive(approach_distance_m, "approach_distance_m");
}

}  // namespace vlpg
