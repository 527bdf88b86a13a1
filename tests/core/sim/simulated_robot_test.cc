#include "core/sim/simulated_robot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/sim_camera_view.h"

namespace vlpg {
namespace {

// A 4 m x 3 m free room with a border wall and one box the camera can see from its centre.
World room() {
  World world{OccupancyGrid::filled(80, 60, 0.05, Pose2{}, OccupancyGrid::kFree), {}};
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < 80; ++x) {
      const bool border = x == 0 || y == 0 || x == 79 || y == 59;
      const bool box = x >= 66 && x <= 72 && y >= 26 && y <= 32;
      if (border || box) world.map.set_value({x, y}, OccupancyGrid::kOccupied);
    }
  }
  WorldObject o;
  o.name = "box_1";
  o.category = "box";
  o.pose = {3.45, 1.45, 0.0};
  o.footprint = {{3.3, 1.3}, {3.6, 1.3}, {3.6, 1.6}, {3.3, 1.6}};
  o.z_max = 0.8;
  world.objects.push_back(o);
  return world;
}

TEST(SimulatedRobotTest, LatestFrameIsThisPeriodsViewFromTheTruePoseAtTheEstimatedPose) {
  SimulatedRobotOptions options;
  options.estimate_offset = {0.2, -0.1, 0.05};
  SimulatedRobot robot(room(), {1.0, 1.5, 0.0}, options);
  const std::optional<CameraFrame> first = robot.latest_frame();
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->sequence, 0u);
  EXPECT_EQ(first->stamp_s, 0.0);
  EXPECT_NEAR(first->camera_pose.x, 1.2, 1e-12);  // The estimate, offset included.
  EXPECT_NEAR(first->camera_pose.theta, 0.05, 1e-12);
  EXPECT_EQ(first->bgr.cols, options.camera.image_width);
  EXPECT_EQ(first->bgr.rows, options.camera.image_height);
  EXPECT_EQ(first->bgr.type(), CV_8UC3);
  const SimCameraView* view = sim_view_of(*first);
  ASSERT_NE(view, nullptr);
  EXPECT_EQ(view->view.pose.x, 1.0);  // Rendered from the true pose.
  ASSERT_EQ(view->view.objects.size(), 1u);
  EXPECT_EQ(view->world->objects.front().name, "box_1");

  robot.command_velocity({0.0, 0.5});
  robot.step();
  const std::optional<CameraFrame> second = robot.latest_frame();
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->sequence, 1u);
  EXPECT_NEAR(second->stamp_s, robot.control_period_s(), 1e-12);
  EXPECT_GT(sim_view_of(*second)->view.pose.theta, 0.0);
}

TEST(SimulatedRobotTest, FramesWithoutPixelsCarryTheViewOnly) {
  SimulatedRobotOptions options;
  options.frame_pixels = false;
  SimulatedRobot robot(room(), {1.0, 1.5, 0.0}, options);
  const std::optional<CameraFrame> frame = robot.latest_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_TRUE(frame->bgr.empty());
  ASSERT_NE(sim_view_of(*frame), nullptr);
  EXPECT_EQ(sim_view_of(*frame)->view.objects.size(), 1u);
}

TEST(SimulatedRobotTest, AFrameWithoutAPrivilegedViewHasNoSimView) {
  EXPECT_EQ(sim_view_of(CameraFrame{}), nullptr);
}

}  // namespace
}  // namespace vlpg
