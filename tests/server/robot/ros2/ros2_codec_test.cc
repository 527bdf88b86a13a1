#include "server/robot/ros2/ros2_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

// The golden files are written by Foxglove's ROS 2 serializer (@foxglove/rosmsg2-serialization)
// from the values below: tests/e2e/ros2/make_cdr_golden.mjs.
namespace vlpg::server::robot::ros2 {
namespace {

std::string golden(const std::string& name) {
  std::ifstream in(
      std::string(VLPG_SOURCE_DIR) + "/tests/server/robot/ros2/golden/" + name + ".cdr",
      std::ios::binary);
  EXPECT_TRUE(in) << name;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expect_yaw_half_radian(const Quaternion& q) {
  EXPECT_DOUBLE_EQ(q.z, std::sin(0.25));
  EXPECT_DOUBLE_EQ(q.w, std::cos(0.25));
}

TEST(Ros2CodecTest, DecodesOdometry) {
  const Odometry m = decode_odometry(golden("odometry"));
  EXPECT_EQ(m.header.stamp.sec, 12);
  EXPECT_EQ(m.header.stamp.nanosec, 250000000U);
  EXPECT_EQ(m.header.frame_id, "odom");
  EXPECT_EQ(m.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(m.pose.position.x, 1.5);
  EXPECT_DOUBLE_EQ(m.pose.position.y, -2.25);
  expect_yaw_half_radian(m.pose.orientation);
  EXPECT_DOUBLE_EQ(m.twist.linear.x, 0.3);
  EXPECT_DOUBLE_EQ(m.twist.angular.z, -0.4);
}

TEST(Ros2CodecTest, DecodesTfMessage) {
  const TfMessage m = decode_tf_message(golden("tf_message"));
  ASSERT_EQ(m.transforms.size(), 2U);
  EXPECT_EQ(m.transforms[0].header.frame_id, "map");
  EXPECT_EQ(m.transforms[0].child_frame_id, "odom");
  EXPECT_DOUBLE_EQ(m.transforms[0].translation.x, 0.5);
  expect_yaw_half_radian(m.transforms[0].rotation);
  EXPECT_EQ(m.transforms[1].header.frame_id, "odom");
  EXPECT_EQ(m.transforms[1].child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(m.transforms[1].translation.y, 2.0);
  EXPECT_DOUBLE_EQ(m.transforms[1].translation.z, 0.1);
}

TEST(Ros2CodecTest, DecodesOccupancyGrid) {
  const OccupancyGridMessage m = decode_occupancy_grid(golden("occupancy_grid"));
  EXPECT_EQ(m.header.frame_id, "map");
  EXPECT_EQ(m.map_load_time.nanosec, 5U);
  EXPECT_FLOAT_EQ(m.resolution, 0.05F);
  EXPECT_EQ(m.width, 3U);
  EXPECT_EQ(m.height, 2U);
  EXPECT_DOUBLE_EQ(m.origin.position.x, -10.0);
  EXPECT_EQ(m.data, std::string("\xff\x00\x64\x32\x00\xff", 6));
}

TEST(Ros2CodecTest, DecodesImages) {
  const CompressedImage c = decode_compressed_image(golden("compressed_image"));
  EXPECT_EQ(c.format, "jpeg");
  EXPECT_EQ(c.data, std::string("\xff\xd8\xff\xd9\x07", 5));
  const Image i = decode_image(golden("image"));
  EXPECT_EQ(i.encoding, "rgb8");
  EXPECT_EQ(i.width, 2U);
  EXPECT_EQ(i.height, 1U);
  EXPECT_EQ(i.step, 6U);
  EXPECT_EQ(i.data, std::string("\xff\x00\x00\x00\x00\xff", 6));
}

TEST(Ros2CodecTest, DecodesCameraInfo) {
  const CameraInfo m = decode_camera_info(golden("camera_info"));
  EXPECT_EQ(m.width, 320U);
  EXPECT_EQ(m.height, 240U);
  EXPECT_EQ(m.distortion_model, "plumb_bob");
  ASSERT_EQ(m.d.size(), 5U);
  EXPECT_DOUBLE_EQ(m.d[1], -0.2);
  EXPECT_DOUBLE_EQ(m.k[0], 277.0);
  EXPECT_DOUBLE_EQ(m.k[2], 160.0);
  EXPECT_DOUBLE_EQ(m.k[5], 120.0);
}

TEST(Ros2CodecTest, EncodesCommandsByteForByteAsFoxglovesSerializer) {
  Twist twist;
  twist.linear.x = 0.25;
  twist.angular.z = 0.75;
  EXPECT_EQ(encode(twist), golden("twist"));
  EXPECT_DOUBLE_EQ(decode_twist(golden("twist")).angular.z, 0.75);

  TwistStamped stamped;
  stamped.header = {{9, 250000000}, "base_link"};
  stamped.twist.linear.x = -0.1;
  stamped.twist.angular.z = 1.5;
  EXPECT_EQ(encode(stamped), golden("twist_stamped"));
  EXPECT_DOUBLE_EQ(decode_twist_stamped(golden("twist_stamped")).twist.angular.z, 1.5);

  PoseStamped goal;
  goal.header = {{10, 250000000}, "map"};
  goal.pose.position = {3.0, 4.0, 0.0};
  goal.pose.orientation = {0.0, 0.0, std::sin(0.25), std::cos(0.25)};
  EXPECT_EQ(encode(goal), golden("pose_stamped"));
  EXPECT_EQ(decode_pose_stamped(golden("pose_stamped")).header.frame_id, "map");

  EXPECT_EQ(encode(String{"stove"}), golden("string"));
  EXPECT_EQ(decode_string(golden("string")).data, "stove");
}

TEST(Ros2CodecTest, RefusesTruncatedPayloadsAtEveryLength) {
  const std::string odometry = golden("odometry");
  for (std::size_t n = 0; n < odometry.size(); ++n) {
    EXPECT_THROW(decode_odometry(odometry.substr(0, n)), CdrError) << n;
  }
}

TEST(Ros2CodecTest, RefusesAnotherTypesPayload) {
  // A Twist on the odometry topic: the first "string" length is a double's bytes.
  EXPECT_THROW(decode_odometry(golden("twist")), CdrError);
  EXPECT_THROW(decode_tf_message(golden("string")), CdrError);
}

TEST(Ros2CodecTest, RefusesASequenceLongerThanThePayload) {
  std::string grid = golden("occupancy_grid");
  // The int8[] length sits right before the 6 cells.
  grid[grid.size() - 10] = '\x7f';
  try {
    decode_occupancy_grid(grid);
    FAIL() << "decoded a sequence longer than its payload";
  } catch (const CdrError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds"), std::string::npos) << e.what();
  }
}

TEST(Ros2CodecTest, ReadsBigEndianAndRefusesUnknownEncapsulations) {
  const std::string be("\x00\x00\x00\x00\x00\x00\x00\x06stove\x00", 14);
  EXPECT_EQ(decode_string(be).data, "stove");
  EXPECT_THROW(decode_string(std::string("\x00\x07\x00\x00\x06\x00\x00\x00stove\x00", 14)),
               CdrError);
}

}  // namespace
}  // namespace vlpg::server::robot::ros2
