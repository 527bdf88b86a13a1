#ifndef VLPG_CORE_SIM_SIM_DETECTOR_OPTIONS_H_
#define VLPG_CORE_SIM_SIM_DETECTOR_OPTIONS_H_

#include "core/sim/concept_space_options.h"

namespace vlpg {

// How the simulated detector errs: noisy box edges, misses, false positives on a confusable
// category (docs/architecture.md, "Choices the paper leaves open").
struct SimDetectorOptions {
  ConceptSpaceOptions space;    // Vocabulary and confusable groups (the vectors are not used).
  double box_sigma_px = 2.0;    // Standard deviation of the noise on each box edge, px, >= 0.
  int min_visible_columns = 4;  // An object seen in fewer image columns is missed, columns, >= 1.
  double miss_probability = 0.05;  // Chance to miss a sufficiently visible object, [0, 1].
  // Chance, when the queried object is not detected, to report a visible confusable one, [0, 1].
  double false_positive_probability = 0.1;
  double true_score = 0.85;           // Mean score of a true detection, (0, 1].
  double false_positive_score = 0.4;  // Mean score of a false positive, [0, true_score].
  double score_sigma = 0.05;          // Standard deviation of the score noise, >= 0.

  // Throws std::invalid_argument naming the offending field and value (space included).
  void validate() const;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_SIM_DETECTOR_OPTIONS_H_
