#ifndef VLPG_SERVER_API_POSE_JSON_H_
#define VLPG_SERVER_API_POSE_JSON_H_

#include <nlohmann/json.hpp>

#include "core/geometry/pose2.h"

namespace vlpg::server {

// A pose as the REST API and the stream send it: {"x": m, "y": m, "theta": rad} in the map
// frame, like a ROS 2 Pose2D. (The robot link speaks ROS's quaternion form: ros_pose_json.)
nlohmann::json pose_json(const Pose2& pose);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_POSE_JSON_H_
