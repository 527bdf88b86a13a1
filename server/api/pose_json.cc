#include "server/api/pose_json.h"

namespace vlpg::server {

nlohmann::json pose_json(const Pose2& pose) {
  return {{"x", pose.x}, {"y", pose.y}, {"theta", pose.theta}};
}

}  // namespace vlpg::server
