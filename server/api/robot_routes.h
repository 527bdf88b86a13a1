#ifndef VLPG_SERVER_API_ROBOT_ROUTES_H_
#define VLPG_SERVER_API_ROBOT_ROUTES_H_

#include "server/http/http_server.h"
#include "server/http/json_log.h"
#include "server/http/metrics_registry.h"
#include "server/http/router.h"
#include "server/robot/robot_link.h"
#include "server/robot/robot_session.h"
#include "server/robot/ros2/ros2_link.h"
#include "server/service/mission_service.h"

namespace vlpg::server {

// GET /api/v1/robot: which robot missions run on and, for the robot link, whether it is
// connected; for a ROS 2 robot ('ros2'), the bridge, each topic's state and why no mission
// can run. 'link' and 'ros2' are null unless in those modes. Everything must outlive the router.
void register_robot_routes(http::Router& router, const MissionService& missions,
                           const robot::RobotLink* link,
                           const robot::ros2::Ros2Link* ros2 = nullptr);
// The robot link's WebSocket at /api/v1/robot (the bearer token guards it like a mutating
// endpoint) and its metrics. Call before server.listen().
void register_robot_link(http::HttpServer& server, http::MetricsRegistry& metrics,
                         robot::RobotLink& link, http::JsonLog& log,
                         const http::WsConnectionOptions& options);

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_ROBOT_ROUTES_H_
