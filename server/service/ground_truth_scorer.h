#ifndef VLPG_SERVER_SERVICE_GROUND_TRUTH_SCORER_H_
#define VLPG_SERVER_SERVICE_GROUND_TRUTH_SCORER_H_

#include <string>

#include "core/eval/ground_truth.h"
#include "core/geometry/pose2.h"

namespace vlpg::server {

// Scores a mission's true end pose where the truth is known: a simulated world (the
// in-process robot's, or the one a simulated remote robot drives in). A real home has none,
// so the service runs without one and its results carry no SAE.
class GroundTruthScorer {
 public:
  virtual ~GroundTruthScorer() = default;
  // How the view from 'true_pose' shows 'object' (paper Sec. V-B).
  virtual GroundTruthScore score(const Pose2& true_pose, const std::string& object) const = 0;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_GROUND_TRUTH_SCORER_H_
