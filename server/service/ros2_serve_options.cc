#include "server/service/ros2_serve_options.h"

namespace vlpg::server {

robot::ros2::Ros2Options ros2_options(const ServeOptions& o) {
  robot::ros2::Ros2Options r;
  r.client.url = o.ros2_bridge;
  r.odom_topic = o.ros2_odom_topic;
  r.tf_topic = o.ros2_tf_topic;
  r.tf_static_topic = o.ros2_tf_static_topic;
  r.map_topic = o.ros2_map_topic;
  r.camera_topic = o.ros2_camera_topic;
  r.camera_info_topic = o.ros2_camera_info_topic;
  r.cmd_vel_topic = o.ros2_cmd_vel_topic;
  r.goal_topic = o.ros2_goal_topic;
  r.detections_topic = o.ros2_detections_topic;
  r.map_frame = o.ros2_map_frame;
  r.odom_frame = o.ros2_odom_frame;
  r.base_frame = o.ros2_base_frame;
  r.control = robot::ros2::parse_ros2_control(o.ros2_control);
  r.odom_timeout_s = o.ros2_odom_timeout_s;
  r.tf_timeout_s = o.ros2_tf_timeout_s;
  return r;
}

}  // namespace vlpg::server
