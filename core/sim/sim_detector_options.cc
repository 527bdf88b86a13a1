#include "core/sim/sim_detector_options.h"

#include <cmath>

#include "core/options/option_checks.h"

namespace vlpg {

void SimDetectorOptions::validate() const {
  const OptionChecks checks("SimDetectorOptions");
  space.validate();
  checks.non_negative(box_sigma_px, "box_sigma_px");
  checks.require(min_visible_columns >= 1, "min_visible_columns", min_visible_columns, ">= 1");
  checks.probability(miss_probability, "miss_probability");
  checks.probability(false_positive_probability, "false_positive_probability");
  checks.require(std::isfinite(true_score) && true_score > 0.0 && true_score <= 1.0, "true_score",
                 true_score, "in (0, 1]");
  checks.require(std::isfinite(false_positive_score) && false_positive_score >= 0.0 &&
                     false_positive_score <= true_score,
                 "false_positive_score", false_positive_score, "in [0, true_score]");
  checks.non_negative(score_sigma, "score_sigma");
}

}  // namespace vlpg
