#include "core/eval/ground_truth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/geometry/angle.h"
#include "core/sim/column_camera.h"

namespace vlpg {
namespace {

WorldObject box(const std::string& name, const std::string& category, double cx, double cy,
                double half = 0.2) {
  WorldObject o;
  o.name = name;
  o.category = category;
  o.aliases = {"Cook Top"};
  o.pose = {cx, cy, 0.0};
  o.footprint = {{cx - half, cy - half},
                 {cx + half, cy - half},
                 {cx + half, cy + half},
                 {cx - half, cy + half}};
  o.z_min = 0.0;
  o.z_max = 1.0;
  return o;
}

// A 10 m x 5 m free room with a stove at (3, 2.5); 'wall_x' > 0 puts a wall across y 1.5..3.5.
World room(double wall_x = -1.0) {
  World world{OccupancyGrid::filled(200, 100, 0.05, {0.0, 0.0, 0.0}, OccupancyGrid::kFree), {}};
  if (wall_x > 0.0) {
    for (int y = 30; y < 70; ++y) world.map.set_value({static_cast<int>(wall_x / 0.05), y}, 100);
  }
  world.objects.push_back(box("stove_1", "stove", 3.0, 2.5));
  return world;
}

TEST(GroundTruthTest, VisibleObjectStraightAheadSucceedsWithZeroError) {
  const World world = room();
  const ColumnCamera camera(world, CameraOptions{});
  const GroundTruthScore s = score_end_pose(world, camera, {1.0, 2.5, 0.0}, "stove");
  EXPECT_TRUE(s.success);
  EXPECT_NEAR(s.angular_error_deg, 0.0, 1e-9);
  ASSERT_TRUE(s.instance.has_value());
  EXPECT_EQ(*s.instance, 0);
  EXPECT_GE(s.visible_columns, 4);
}

TEST(GroundTruthTest, AngularErrorIsHeadingAgainstLineOfSight) {
  const World world = room();
  const ColumnCamera camera(world, CameraOptions{});
  const GroundTruthScore s = score_end_pose(world, camera, {1.0, 2.5, deg_to_rad(30.0)}, "stove");
  EXPECT_TRUE(s.success);
  EXPECT_NEAR(s.angular_error_deg, 30.0, 1e-9);
  // Line of sight from (1, 0.5) to (3, 2.5) is at 45 degrees; heading -45 degrees is 90 off.
  const GroundTruthScore off =
      score_end_pose(world, camera, {1.0, 0.5, deg_to_rad(-45.0)}, "stove");
  EXPECT_FALSE(off.success);
  EXPECT_NEAR(off.angular_error_deg, 90.0, 1e-9);
}

TEST(GroundTruthTest, ObjectBehindTheRobotFails) {
  const World world = room();
  const ColumnCamera camera(world, CameraOptions{});
  const GroundTruthScore s = score_end_pose(world, camera, {1.0, 2.5, kPi}, "stove");
  EXPECT_FALSE(s.success);
  EXPECT_NEAR(s.angular_error_deg, 180.0, 1e-9);
  ASSERT_TRUE(s.instance.has_value());  // The nearest instance, although unseen.
  EXPECT_EQ(s.visible_columns, 0);
}

TEST(GroundTruthTest, WallBetweenRobotAndObjectOccludes) {
  const World world = room(2.0);
  const ColumnCamera camera(world, CameraOptions{});
  const GroundTruthScore s = score_end_pose(world, camera, {1.0, 2.5, 0.0}, "stove");
  EXPECT_FALSE(s.success);
  EXPECT_NEAR(s.angular_error_deg, 0.0, 1e-9);
  // Without the wall the same pose sees it.
  const World open = room();
  EXPECT_TRUE(
      score_end_pose(open, ColumnCamera(open, CameraOptions{}), {1.0, 2.5, 0.0}, "stove").success);
}

TEST(GroundTruthTest, ObjectBeyondCameraRangeFails) {
  const World world = room();
  CameraOptions camera_options;
  camera_options.max_range_m = 4.0;
  const ColumnCamera camera(world, camera_options);
  EXPECT_TRUE(score_end_pose(world, camera, {6.5, 2.5, kPi}, "stove").success);   // 3.5 m.
  EXPECT_FALSE(score_end_pose(world, camera, {8.5, 2.5, kPi}, "stove").success);  // 5.5 m.
}

TEST(GroundTruthTest, MatchesAliasesAndPromptsLikeTheDetector) {
  const World world = room();
  const ColumnCamera camera(world, CameraOptions{});
  EXPECT_TRUE(score_end_pose(world, camera, {1.0, 2.5, 0.0}, "cook   top").success);
  EXPECT_TRUE(score_end_pose(world, camera, {1.0, 2.5, 0.0}, "A photo of a Stove.").success);
  const GroundTruthScore none = score_end_pose(world, camera, {1.0, 2.5, 0.0}, "oven");
  EXPECT_FALSE(none.success);
  EXPECT_FALSE(none.instance.has_value());
  EXPECT_EQ(none.angular_error_deg, 180.0);
}

TEST(GroundTruthTest, MeasuresToNearestVisibleInstanceBeforeNearestOverall) {
  World world = room();
  world.objects.push_back(box("stove_2", "stove", 0.5, 2.5));  // Nearer, behind the robot.
  const ColumnCamera camera(world, CameraOptions{});
  const GroundTruthScore s = score_end_pose(world, camera, {1.0, 2.5, 0.0}, "stove");
  EXPECT_TRUE(s.success);
  EXPECT_EQ(*s.instance, 0);
  EXPECT_NEAR(s.angular_error_deg, 0.0, 1e-9);
}

TEST(GroundTruthTest, MinVisibleColumnsIsRespectedAndValidated) {
  const World world = room();
  const ColumnCamera camera(world, CameraOptions{});
  const CameraView view = camera.render_view({1.0, 2.5, 0.0});
  GroundTruthOptions strict;
  strict.min_visible_columns = 641;  // More than the image has.
  EXPECT_FALSE(score_end_view(world, view, "stove", strict).success);
  EXPECT_TRUE(score_end_view(world, view, "stove").success);
  GroundTruthOptions bad;
  bad.min_visible_columns = 0;
  EXPECT_THROW(score_end_view(world, view, "stove", bad), std::invalid_argument);
  CameraView broken = view;
  broken.objects.push_back({7, 10, 0, 9, 0, 9, 1.0, 0.1});
  EXPECT_THROW(score_end_view(world, broken, "stove"), std::invalid_argument);
}

TEST(GroundTruthTest, ObjectCenterIsTheFootprintCentroid) {
  WorldObject triangle;
  triangle.pose = {9.0, 9.0, 0.0};
  triangle.footprint = {{0.0, 0.0}, {3.0, 0.0}, {0.0, 3.0}};
  EXPECT_NEAR(object_center(triangle).x(), 1.0, 1e-12);
  EXPECT_NEAR(object_center(triangle).y(), 1.0, 1e-12);
  triangle.footprint.clear();
  EXPECT_EQ(object_center(triangle), Eigen::Vector2d(9.0, 9.0));
  const World world = room();
  const std::vector<Pose2> centers = instance_centers(world, "stove");
  ASSERT_EQ(centers.size(), 1u);
  EXPECT_NEAR(centers[0].x, 3.0, 1e-12);
  EXPECT_NEAR(centers[0].y, 2.5, 1e-12);
  EXPECT_TRUE(instance_centers(world, "oven").empty());
}

}  // namespace
}  // namespace vlpg
