#ifndef VLPG_SERVER_SERVICE_WORLD_GROUND_TRUTH_H_
#define VLPG_SERVER_SERVICE_WORLD_GROUND_TRUTH_H_

#include <string>

#include "core/sim/column_camera.h"
#include "core/sim/world.h"
#include "server/service/ground_truth_scorer.h"

namespace vlpg::server {

// Ground truth of a simulated world: renders the true end view with the robot's camera.
class WorldGroundTruth final : public GroundTruthScorer {
 public:
  // Keeps a reference to 'world', which must outlive this.
  WorldGroundTruth(const World& world, const CameraOptions& camera);

  GroundTruthScore score(const Pose2& true_pose, const std::string& object) const override;

 private:
  const World& world_;
  ColumnCamera camera_;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_WORLD_GROUND_TRUTH_H_
