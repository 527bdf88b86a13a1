#include "server/service/world_ground_truth.h"

namespace vlpg::server {

WorldGroundTruth::WorldGroundTruth(const World& world, const CameraOptions& camera)
    : world_(world), camera_(world, camera) {}

GroundTruthScore WorldGroundTruth::score(const Pose2& true_pose, const std::string& object) const {
  return score_end_pose(world_, camera_, true_pose, object);
}

}  // namespace vlpg::server
