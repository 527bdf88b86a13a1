#ifndef VLPG_SERVER_SERVICE_ROS2_SERVE_OPTIONS_H_
#define VLPG_SERVER_SERVICE_ROS2_SERVE_OPTIONS_H_

#include "server/robot/ros2/ros2_options.h"
#include "server/service/serve_options.h"

namespace vlpg::server {

// The ros2_* settings of 'options' as the ROS 2 robot's options (the rest keep their defaults).
// Throws std::invalid_argument for an unknown ros2_control.
robot::ros2::Ros2Options ros2_options(const ServeOptions& options);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_ROS2_SERVE_OPTIONS_H_
