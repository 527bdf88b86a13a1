#include "server/robot/ros2/ros2_options.h"

#include <stdexcept>

namespace vlpg::server::robot::ros2 {
namespace {

void require_topic(const std::string& name, const std::string& topic, bool optional) {
  if (topic.empty() && optional) return;
  if (topic.empty() || topic.front() != '/' || topic.find(' ') != std::string::npos) {
    throw std::invalid_argument("Ros2Options." + name + " must be an absolute ROS topic name (\"/" +
                                "odom\"), got '" + topic + "'");
  }
}

void require_positive(const std::string& name, double value) {
  if (!(value > 0.0)) throw std::invalid_argument("Ros2Options." + name + " must be > 0");
}

}  // namespace

Ros2Control parse_ros2_control(const std::string& text) {
  if (text == "auto") return Ros2Control::kAuto;
  if (text == "cmd_vel") return Ros2Control::kCmdVel;
  if (text == "goal_pose") return Ros2Control::kGoalPose;
  throw std::invalid_argument("ros2_control must be auto, cmd_vel or goal_pose, got '" + text +
                              "'");
}

void Ros2Options::validate() const {
  client.validate();
  require_topic("odom_topic", odom_topic, false);
  require_topic("tf_topic", tf_topic, false);
  require_topic("tf_static_topic", tf_static_topic, false);
  require_topic("map_topic", map_topic, false);
  require_topic("camera_topic", camera_topic, false);
  require_topic("camera_info_topic", camera_info_topic, true);
  require_topic("cmd_vel_topic", cmd_vel_topic, false);
  require_topic("goal_topic", goal_topic, false);
  require_topic("detections_topic", detections_topic, true);
  require_topic("detection_target_topic", detection_target_topic, false);
  if (map_frame.empty() || odom_frame.empty() || base_frame.empty()) {
    throw std::invalid_argument(
        "Ros2Options.map_frame, odom_frame and base_frame must not be empty");
  }
  require_positive("odom_timeout_s", odom_timeout_s);
  require_positive("tf_timeout_s", tf_timeout_s);
  require_positive("topic_grace_s", topic_grace_s);
  require_positive("goal_tolerance_m", goal_tolerance_m);
  require_positive("goal_timeout_s", goal_timeout_s);
  require_positive("rest_speed_mps", rest_speed_mps);
  require_positive("rest_turn_radps", rest_turn_radps);
}

}  // namespace vlpg::server::robot::ros2
