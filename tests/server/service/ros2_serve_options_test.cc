#include "server/service/ros2_serve_options.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace vlpg::server {
namespace {

ServeOptions resolve(std::vector<std::string> args) { return resolve_serve_options(args, {}); }

std::string error_of(std::vector<std::string> args) {
  try {
    resolve(std::move(args));
  } catch (const ServeConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Ros2ServeOptionsTest, FlagsAndVariablesReachTheRos2Options) {
  const ServeOptions o = resolve_serve_options(
      std::vector<std::string>{"--robot", "ros2", "--ros2-bridge", "ws://tb4.local:9000",
                               "--ros2-camera-topic", "/oakd/rgb/preview/image_raw",
                               "--ros2-control", "goal_pose"},
      {{"VLPG_ROS2_ODOM_FRAME", "map"}});
  const robot::ros2::Ros2Options r = ros2_options(o);
  EXPECT_EQ(r.client.url, "ws://tb4.local:9000");
  EXPECT_EQ(r.camera_topic, "/oakd/rgb/preview/image_raw");
  EXPECT_EQ(r.control, robot::ros2::Ros2Control::kGoalPose);
  EXPECT_EQ(r.odom_frame, "map");
  EXPECT_EQ(r.odom_topic, "/odom") << "ROS defaults for the rest";
}

TEST(Ros2ServeOptionsTest, BadValuesNameTheirKey) {
  EXPECT_NE(error_of({"--robot", "ros3"}).find("must be sim, remote or ros2"), std::string::npos);
  EXPECT_NE(error_of({"--ros2-bridge", "http://robot:8765"}).find("ros2_bridge"),
            std::string::npos);
  EXPECT_NE(error_of({"--ros2-odom-topic", "odom"}).find("ros2_odom_topic"), std::string::npos);
  EXPECT_NE(error_of({"--ros2-control", "teleport"}).find("ros2_control"), std::string::npos);
  EXPECT_NE(error_of({"--ros2-tf-timeout-s", "0"}).find("ros2_tf_timeout_s"), std::string::npos);
  EXPECT_EQ(error_of({"--ros2-camera-info-topic", ""}), "") << "optional topics may be off";
}

TEST(Ros2ServeOptionsTest, TheHelpListsTheRos2Settings) {
  const std::string usage = serve_usage();
  EXPECT_NE(usage.find("--ros2-bridge / VLPG_ROS2_BRIDGE (default ws://127.0.0.1:8765)"),
            std::string::npos);
  EXPECT_NE(usage.find("--ros2-detections-topic"), std::string::npos);
}

}  // namespace
}  // namespace vlpg::server
