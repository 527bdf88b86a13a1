#include "core/nav/mission_options.h"

#include "core/options/option_checks.h"

namespace vlpg {

void MissionOptions::validate() const {
  const OptionChecks checks("MissionOptions");
  checks.require(max_clusters >= 1, "max_clusters", max_clusters, ">= 1");
  checks.positive(max_duration_s, "max_duration_s");
  checks.non_negative(look_dwell_s, "look_dwell_s");
  checks.require(confirm_detections >= 1, "confirm_detections", confirm_detections, ">= 1");
  checks.require(min_detection_score >= 0.0 && min_detection_score <= 1.0, "min_detection_score",
                 min_detection_score, "in [0, 1]");
  checks.positive(centering_engage_m, "centering_engage_m");
  checks.positive(centred_px, "centred_px");
  checks.positive(settle_speed_mps, "settle_speed_mps");
  checks.positive(settle_turn_radps, "settle_turn_radps");
  checks.require(settle_cycles >= 1, "settle_cycles", settle_cycles, ">= 1");
  checks.positive(center_timeout_s, "center_timeout_s");
  checks.positive(lost_timeout_s, "lost_timeout_s");
  camera.validate();
  query.validate();
  centering_term.validate();
  search.validate();
  navigation.validate();
  unknown_search.validate();
}

}  // namespace vlpg
