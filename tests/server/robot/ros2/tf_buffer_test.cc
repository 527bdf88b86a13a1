#include "server/robot/ros2/tf_buffer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vlpg::server::robot::ros2 {
namespace {

TransformStamped transform(const std::string& parent, const std::string& child, double x, double y,
                           double yaw, int sec) {
  TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp.sec = sec;
  t.child_frame_id = child;
  t.translation = {x, y, 0.0};
  t.rotation = {0.0, 0.0, std::sin(yaw / 2.0), std::cos(yaw / 2.0)};
  return t;
}

TEST(TfBufferTest, ComposesTheChainFromSourceUpToTarget) {
  TfBuffer tf;
  tf.add({{transform("map", "odom", 1.0, 0.0, M_PI / 2.0, 10)}}, false);
  tf.add({{transform("odom", "base_link", 2.0, 0.0, 0.0, 12)}}, false);
  const auto t = tf.lookup("map", "base_link");
  ASSERT_TRUE(t);
  // base_link is 2 m along odom's x, which points along the map's y.
  EXPECT_NEAR(t->pose.x, 1.0, 1e-12);
  EXPECT_NEAR(t->pose.y, 2.0, 1e-12);
  EXPECT_NEAR(t->pose.theta, M_PI / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(t->stamp_s, 10.0) << "the oldest link's stamp";
  EXPECT_FALSE(t->is_static);
}

TEST(TfBufferTest, StaticLinksDoNotAgeAndLeadingSlashesAreIgnored) {
  TfBuffer tf;
  tf.add({{transform("/map", "/odom", 0.5, 0.0, 0.0, 0)}}, true);
  const auto t = tf.lookup("map", "odom");
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->is_static);
  EXPECT_DOUBLE_EQ(t->pose.x, 0.5);
  EXPECT_TRUE(tf.lookup("map", "map"));
}

TEST(TfBufferTest, ABrokenOrCyclicChainIsNotFound) {
  TfBuffer tf;
  tf.add({{transform("odom", "base_link", 0, 0, 0, 1)}}, false);
  EXPECT_FALSE(tf.lookup("map", "base_link"));
  tf.add({{transform("base_link", "odom", 0, 0, 0, 1)}}, false);
  EXPECT_FALSE(tf.lookup("map", "base_link"));
}

TEST(TfBufferTest, YawOfAQuaternion) {
  EXPECT_NEAR(yaw_of({0.0, 0.0, std::sin(-1.2), std::cos(-1.2)}), -2.4, 1e-12);
  EXPECT_NEAR(yaw_of({}), 0.0, 1e-12);
}

}  // namespace
}  // namespace vlpg::server::robot::ros2
