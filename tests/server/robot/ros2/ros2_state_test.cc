#include "server/robot/ros2/ros2_state.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vlpg::server::robot::ros2 {
namespace {

TransformStamped map_to_odom(double x, int sec) {
  TransformStamped t;
  t.header.frame_id = "map";
  t.header.stamp.sec = sec;
  t.child_frame_id = "odom";
  t.translation = {x, 0.0, 0.0};
  return t;
}

Odometry odometry(double x, int sec) {
  Odometry m;
  m.header.frame_id = "odom";
  m.header.stamp.sec = sec;
  m.child_frame_id = "base_link";
  m.pose.position.x = x;
  m.twist.linear.x = 0.2;
  m.twist.angular.z = -0.1;
  return m;
}

class Ros2StateTest : public ::testing::Test {
 protected:
  Ros2Options options_;
  Ros2State state_{options_};
};

TEST_F(Ros2StateTest, OdometryIsPutInTheMapFrameThroughTf) {
  state_.reset(1);
  state_.on_odometry(odometry(1.0, 5));
  ASSERT_TRUE(state_.snapshot().pose_problem);
  EXPECT_NE(state_.snapshot().pose_problem->find("no transform from map to odom"),
            std::string::npos);
  state_.on_tf({{map_to_odom(2.0, 5)}}, false);
  state_.on_odometry(odometry(1.0, 6));
  const Ros2Snapshot& s = state_.snapshot();
  EXPECT_FALSE(s.pose_problem);
  EXPECT_DOUBLE_EQ(s.state.pose.x, 3.0);
  EXPECT_DOUBLE_EQ(s.state.v_mps, 0.2);
  EXPECT_DOUBLE_EQ(s.state.w_radps, -0.1);
  EXPECT_DOUBLE_EQ(*s.odometry_stamp_s, 6.0);
  EXPECT_EQ(s.odometry_count, 2U);
}

TEST_F(Ros2StateTest, AStaleTransformIsAProblemThatNamesItsAge) {
  state_.reset(1);
  state_.on_tf({{map_to_odom(0.0, 10)}}, false);
  state_.on_odometry(odometry(0.0, 12));
  EXPECT_FALSE(state_.snapshot().pose_problem) << "2 s is within tf_timeout_s";
  state_.on_odometry(odometry(0.0, 13));
  ASSERT_TRUE(state_.snapshot().pose_problem);
  EXPECT_NE(state_.snapshot().pose_problem->find("stale: 3 s older"), std::string::npos)
      << *state_.snapshot().pose_problem;
}

TEST_F(Ros2StateTest, ARobotWithoutALocalizerNeedsNoTf) {
  options_.odom_frame = "map";
  Odometry m = odometry(4.0, 1);
  m.header.frame_id = "map";
  state_.on_odometry(m);
  EXPECT_FALSE(state_.snapshot().pose_problem);
  EXPECT_DOUBLE_EQ(state_.snapshot().state.pose.x, 4.0);
}

TEST_F(Ros2StateTest, MapsBecomeThePlannersGridOrAreRefused) {
  OccupancyGridMessage m;
  m.resolution = 0.05F;
  m.width = 2;
  m.height = 1;
  m.origin.position.x = -1.0;
  m.data = std::string("\x00\x64", 2);
  state_.on_map(m);
  ASSERT_TRUE(state_.snapshot().map);
  EXPECT_EQ(state_.snapshot().map->width(), 2);
  EXPECT_TRUE(state_.snapshot().map->is_occupied({1, 0}));
  EXPECT_EQ(state_.snapshot().map_version, 1U);

  m.data = std::string("\x00", 1);
  EXPECT_THROW(state_.on_map(m), Ros2MessageError) << "fewer cells than width x height";
  m.data = std::string("\x00\x70", 2);
  EXPECT_THROW(state_.on_map(m), Ros2MessageError) << "a cell of 112";
  EXPECT_EQ(state_.snapshot().map_version, 1U);
}

TEST_F(Ros2StateTest, FramesCarryThePoseTheyWereTakenAtAndANewSessionDropsThem) {
  state_.reset(1);
  state_.on_tf({{map_to_odom(1.0, 1)}}, false);
  state_.on_odometry(odometry(0.5, 1));
  CompressedImage image;
  image.header.stamp.sec = 1;
  image.format = "jpeg";
  state_.on_compressed_image(image);
  ASSERT_TRUE(state_.snapshot().frame);
  EXPECT_DOUBLE_EQ(state_.snapshot().frame->camera_pose.x, 1.5);
  state_.reset(2);
  EXPECT_FALSE(state_.snapshot().frame);
  EXPECT_FALSE(state_.snapshot().odometry_stamp_s);
  EXPECT_EQ(state_.snapshot().frame_count, 1U) << "counters survive the session";
}

TEST_F(Ros2StateTest, DetectionsAreTheRobotLinksDetectionMessage) {
  state_.on_detection(
      R"({"op":"detection","header":{"stamp":{"sec":3,"nanosec":0},"frame_id":"map"},)"
      R"("object":"stove","camera_pose":{"position":{"x":1,"y":2,"z":0},)"
      R"("orientation":{"x":0,"y":0,"z":0,"w":1}},"detection":null})");
  ASSERT_TRUE(state_.snapshot().detection);
  EXPECT_EQ(state_.snapshot().detection->object, "stove");
  EXPECT_FALSE(state_.snapshot().detection->detection);
  EXPECT_THROW(state_.on_detection(R"({"op":"stop"})"), RobotProtocolError);
}

}  // namespace
}  // namespace vlpg::server::robot::ros2
