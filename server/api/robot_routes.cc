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

json topic_json(const robot::ros2::TopicStatus& t) {
  return {{"role", t.role},         {"topic", t.topic},     {"types", t.types},
          {"required", t.required}, {"state", t.state},     {"advertised_type", t.advertised_type},
          {"messages", t.messages}, {"invalid", t.invalid}, {"bytes", t.bytes}};
}

// A ROS 2 robot: the bridge, every topic read with its state, and why no mission can run.
json ros2_status_json(const MissionService& missions, const robot::ros2::Ros2Link& link) {
  const robot::ros2::Ros2LinkStatus s = link.status();
  json topics = json::array();
  for (const auto& t : s.topics) topics.push_back(topic_json(t));
  const auto problem = link.problem();
  return {{"mode", missions.robot_mode()},
          {"connected", s.connected},
          {"bridge", s.url},
          {"name", s.connected ? json(s.server_name) : json()},
          {"session", s.connected ? json(s.session) : json()},
          {"capabilities", s.connected ? capabilities_json(s.capabilities) : json::array()},
          {"cmd_vel_type", s.cmd_vel_type},
          {"odometry_age_s", s.odometry_age_s >= 0.0 ? json(s.odometry_age_s) : json()},
          {"connections", s.connections},
          {"topics", topics},
          {"problem", problem ? json(*problem) : json()},
          {"messages_out", s.messages_out},
          {"bytes_in", s.bytes_in},
          {"bytes_out", s.bytes_out}};
}

json robot_status_json(const MissionService& missions, const robot::RobotLink* link,
                       const robot::ros2::Ros2Link* ros2) {
  if (ros2) return ros2_status_json(missions, *ros2);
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
                           const robot::RobotLink* link, const robot::ros2::Ros2Link* ros2) {
  router.add("GET", "/api/v1/robot", http::RouteAccess::kRead,
             [&missions, link, ros2](const http::RouteRequest&) {
               return http::json_response(200, robot_status_json(missions, link, ros2));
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
  metrics.counter_callback(
      "vlpg_robot_stale_messages_total",
      "robot odometry, frames and detections stamped before the last of their kind (dropped)",
      [&link] { return static_cast<double>(link.status().stale_messages); });
  metrics.counter_callback(
      "vlpg_robot_undecodable_frames_total", "robot camera frames the service could not decode",
      [&link] { return static_cast<double>(link.status().undecodable_frames); });
}

}  // namespace vlpg::server
