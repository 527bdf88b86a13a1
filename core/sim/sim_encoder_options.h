#ifndef VLPG_CORE_SIM_SIM_ENCODER_OPTIONS_H_
#define VLPG_CORE_SIM_SIM_ENCODER_OPTIONS_H_

#include "core/sim/concept_space_options.h"

namespace vlpg {

// How the simulated encoder mixes what a view shows into its embedding. The defaults are
// calibrated for the two-prompt softmax of paper eq. 3 with logit scale 100: an object
// covering >= 5% of the image scores > 0.9 even in a crowded view, a view without it (and without
// a confusable object) scores < 0.1 (sim_encoder_test.cc, CalibrationOverRandomViews).
struct SimEncoderOptions {
  ConceptSpaceOptions space;    // The vocabulary and its concept vectors.
  double room_weight = 0.18;    // Weight of the room/background direction in every view, >= 0.
  double wall_weight = 0.05;    // Extra room weight times (uncovered share)^share_exponent, >= 0.
  double share_exponent = 0.3;  // An object weighs image_share^share_exponent, in (0, 1].
  double view_noise = 0.05;     // Expected norm of the Gaussian noise on a unit view, >= 0.

  // Throws std::invalid_argument naming the offending field and value (space included).
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_SIM_ENCODER_OPTIONS_H_
