#ifndef VLPG_SERVER_ROBOT_ROS2_ROS2_OPTIONS_H_
#define VLPG_SERVER_ROBOT_ROS2_ROS2_OPTIONS_H_

#include <string>

#include "server/robot/ros2/foxglove_client.h"

namespace vlpg::server::robot::ros2 {

// How missions move a ROS 2 robot.
enum class Ros2Control {
  kAuto,      // goal_pose when the bridge advertises the goal topic (Nav2 runs), else cmd_vel.
  kCmdVel,    // The service plans and sends velocities on cmd_vel_topic.
  kGoalPose,  // The robot's navigation stack drives to poses published on goal_topic.
};
// "auto", "cmd_vel", "goal_pose"; throws std::invalid_argument for anything else.
Ros2Control parse_ros2_control(const std::string& text);

// A ROS 2 robot behind foxglove_bridge: its topics and frames (ROS defaults, a TurtleBot 4
// needs only a camera topic; docs/ros2.md) and how stale its data may get.
struct Ros2Options {
  FoxgloveClientOptions client;
  std::string odom_topic = "/odom";            // nav_msgs/Odometry, odom_frame -> base_frame.
  std::string tf_topic = "/tf";                // tf2_msgs/TFMessage.
  std::string tf_static_topic = "/tf_static";  // tf2_msgs/TFMessage, latched.
  std::string map_topic = "/map";              // nav_msgs/OccupancyGrid, latched.
  // sensor_msgs/CompressedImage (JPEG or PNG) or sensor_msgs/Image (rgb8, bgr8, mono8).
  std::string camera_topic = "/camera/image_raw/compressed";
  std::string camera_info_topic = "/camera/camera_info";  // Optional; "" for none.
  std::string cmd_vel_topic = "/cmd_vel";                 // geometry_msgs/Twist or TwistStamped.
  std::string goal_topic = "/goal_pose";                  // geometry_msgs/PoseStamped, Nav2's.
  // Optional detections from a node on the robot: std_msgs/String holding the robot link's
  // "detection" message; the service then publishes the phrase it wants on
  // detection_target_topic (std_msgs/String) and runs no detector of its own. "" for none.
  std::string detections_topic;
  std::string detection_target_topic = "/vlpg/detection_target";
  std::string map_frame = "map";         // The frame of the map and of every goal.
  std::string odom_frame = "odom";       // Odometry's frame; = map_frame when nothing localizes.
  std::string base_frame = "base_link";  // The robot (and, here, its camera's) frame.
  Ros2Control control = Ros2Control::kAuto;
  double odom_timeout_s = 1.0;  // No odometry for this long (wall time) stops missions, s, > 0.
  // A map -> odom transform older than this (robot time, against the odometry) stops
  // missions, s, > 0. Localizers publish it at 10-50 Hz.
  double tf_timeout_s = 2.0;
  double topic_grace_s = 3.0;     // A required topic not advertised this long after connecting
                                  // is reported missing, s, > 0.
  double goal_tolerance_m = 0.3;  // goal_pose robots: at rest this close has arrived, m, > 0.
  double goal_timeout_s = 120.0;  // ... and failed after this long without arriving, s, > 0.
  double rest_speed_mps = 0.05;   // Slower than this (and rest_turn_radps) is at rest, > 0.
  double rest_turn_radps = 0.1;

  // Throws std::invalid_argument naming the first invalid field.
  void validate() const;
};

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_ROS2_OPTIONS_H_
