#include "server/api/robot_routes.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <utility>

#include "server/http/websocket_upgrade.h"

namespace vlpg::server {

using nlohmann::json;

namespace {

json capabilities_json(const RobotCapabilities& c) {
  json caps = json::array();
  if (c.cmd_vel) caps.push_back("cmd_vel");
  if (c.goal_pose) caps.push_back("goal_pose");
  return caps;
}

json robot_status_json(const MissionService& missions, const robot::RobotLink* link) {
  json out = {{"mode", missions.robot_mode()}};
  if (!link) {
    out["connected"] = true;
    out["name"] = "simulated (in-process)";
    out["capabilities"] = json::array({"cmd_vel"});
    return out;
  }
  const robot::RobotLinkStatus s = link->status();
  out["connected"] = s.connected;
  out["name"] = s.connected ? json(s.name) : json();
  out["session"] = s.connected ? json(s.session) : json();
  out["capabilities"] = s.connected ? capabilities_json(s.capabilities) : json::array();
  out["odometry_age_s"] = s.odometry_age_s >= 0.0 ? json(s.odometry_age_s) : json();
  out["connections"] = s.connections;
  out["rejected"] = s.rejected;
  out["messages_in"] = s.messages_in;
  out["invalid_messages"] = s.invalid_messages;
  out["messages_out"] = s.messages_out;
  return out;
}

}  // namespace

void register_robot_routes(http::Router& router, const MissionService& missions,
                           const robot::RobotLink* link) {
  router.add("GET", "/api/v1/robot", http::RouteAccess::kRead,
             [&missions, link](const http::RouteRequest&) {
               return http::json_response(200, robot_status_json(missions, link));
             });
}

void register_robot_link(http::HttpServer& server, http::MetricsRegistry& metrics,
                         robot::RobotLink& link, http::JsonLog& log,
                         const http::WsConnectionOptions& options) {
  options.validate();
  server.add_websocket_endpoint(robot::kRobotLinkPath, http::RouteAccess::kMutating,
                                [&link, &log, options](http::UpgradedConnection&& c) {
                                  std::make_shared<robot::RobotSession>(std::move(c.socket), link,
                                                                        log, options)
                                      ->run(std::move(c.request));
                                });
  metrics.gauge_callback("vlpg_robot_connected", "1 while a robot is connected over the link",
                         [&link] { return link.status().connected ? 1.0 : 0.0; });
  metrics.counter_callback("vlpg_robot_connections_total", "robots that said hello",
                           [&link] { return static_cast<double>(link.status().connections); });
  metrics.counter_callback("vlpg_robot_rejected_total",
                           "robot connections refused (another robot was connected)",
                           [&link] { return static_cast<double>(link.status().rejected); });
  const char* const messages_help =
      "robot-link messages (in: accepted from the robot; out: queued for it)";
  metrics.counter_callback("vlpg_robot_messages_total", messages_help,
                           [&link] { return static_cast<double>(link.status().messages_in); },
                           {{"direction", "in"}});
  metrics.counter_callback("vlpg_robot_messages_total", messages_help,
                           [&link] { return static_cast<double>(link.status().messages_out); },
                           {{"direction", "out"}});
  metrics.counter_callback("vlpg_robot_invalid_messages_total",
                           "robot-link messages refused with an error reply",
                           [&link] { return static_cast<double>(link.status().invalid_messages); });
}

}  // namespace vlpg::server
