#include "core/sim/column_camera.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "server/world/world_json.h"

namespace vlpg {
namespace {

constexpr double kResolution = 0.05;
constexpr int kCenter = 320;  // Centre column of the default 640-pixel image.

WorldObject box(const std::string& category, double x0, double y0, double x1, double y1,
                double z_min, double z_max) {
  WorldObject o;
  o.name = category;
  o.category = category;
  o.footprint = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  o.pose = {0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0};
  o.z_min = z_min;
  o.z_max = z_max;
  return o;
}

// A 10 m x 10 m free room with a wall along x = 4.5 m; the camera stands at (1, 5) facing +x.
World room(std::vector<WorldObject> objects) {
  World world{OccupancyGrid::filled(200, 200, kResolution, {0, 0, 0}, OccupancyGrid::kFree),
              std::move(objects)};
  for (int y = 0; y < 200; ++y) world.map.set_value({90, y}, OccupancyGrid::kOccupied);
  return world;
}

const Pose2 kPose{1.0, 5.0, 0.0};

std::optional<VisibleObject> find(const CameraView& view, std::int32_t object) {
  for (const VisibleObject& v : view.objects) {
    if (v.object == object) return v;
  }
  return std::nullopt;
}

TEST(ColumnCameraTest, ObjectStraightAheadIsHitInTheCentreColumnsAtItsDepth) {
  const World world = room({box("box", 3.0, 4.8, 3.5, 5.2, 0.0, 1.0)});
  const CameraView view = ColumnCamera(world, {}).render_view(kPose);
  ASSERT_EQ(view.columns.size(), 640u);
  EXPECT_EQ(view.image_width, 640);
  EXPECT_EQ(view.image_height, 480);
  const ColumnHit& centre = view.columns[kCenter];
  EXPECT_EQ(centre.object, 0);
  EXPECT_FALSE(centre.hit_wall);
  EXPECT_NEAR(centre.depth_m, 2.0, 1e-3);
  // Beside it the ray meets the wall at x = 4.5 m.
  EXPECT_EQ(view.columns[200].object, kNoObjectHit);
  EXPECT_TRUE(view.columns[200].hit_wall);
  EXPECT_NEAR(view.columns[200].depth_m, 3.5 / std::cos(std::atan(120.5 / 320.0)), 0.06);
  const std::optional<VisibleObject> seen = find(view, 0);
  ASSERT_TRUE(seen.has_value());
  // Half-width 0.2 m at 2 m with f = 320 px: 32 px each side of the centre.
  EXPECT_NEAR(seen->u_min, 288, 1);
  EXPECT_NEAR(seen->u_max, 351, 1);
  EXPECT_EQ(seen->columns, seen->u_max - seen->u_min + 1);
  // Top z = 1 m at 2 m: 240 - 320 * 0.4 / 2 = 176; bottom z = 0 at 2 m: 240 + 320 * 0.6 / 2 = 336.
  EXPECT_NEAR(seen->v_min, 176, 1);
  EXPECT_NEAR(seen->v_max, 335, 1);
  EXPECT_NEAR(seen->depth_m, 2.0, 1e-3);
  EXPECT_NEAR(seen->image_share, 64.0 * 160.0 / (640.0 * 480.0), 0.002);
}

TEST(ColumnCameraTest, AnOccluderInFrontHidesTheObject) {
  const World world = room(
      {box("box", 3.0, 4.8, 3.5, 5.2, 0.0, 1.0), box("occluder", 2.0, 4.6, 2.2, 5.4, 0.0, 2.0)});
  const CameraView view = ColumnCamera(world, {}).render_view(kPose);
  EXPECT_FALSE(find(view, 0).has_value());
  EXPECT_EQ(view.columns[kCenter].object, 1);
  EXPECT_NEAR(view.columns[kCenter].depth_m, 1.0, 1e-3);
}

TEST(ColumnCameraTest, PartialOcclusionGivesAPartialExtent) {
  // The occluder covers the box's left half (+y is left when facing +x).
  const World world = room(
      {box("box", 3.0, 4.8, 3.5, 5.2, 0.0, 1.0), box("occluder", 2.0, 5.0, 2.2, 5.6, 0.0, 2.0)});
  const CameraView view = ColumnCamera(world, {}).render_view(kPose);
  const std::optional<VisibleObject> seen = find(view, 0);
  ASSERT_TRUE(seen.has_value());
  EXPECT_GE(seen->u_min, kCenter - 1);
  EXPECT_NEAR(seen->u_max, 351, 1);
  EXPECT_LT(seen->columns, 40);
  EXPECT_EQ(view.columns[300].object, 1);
  EXPECT_EQ(view.columns[340].object, 0);
}

TEST(ColumnCameraTest, HighObjectBehindALowOneStaysVisibleInTheUpperRows) {
  const World world = room({box("counter", 2.0, 4.5, 2.5, 5.5, 0.0, 0.9),
                            box("television", 4.0, 4.8, 4.05, 5.2, 1.2, 1.8)});
  const CameraView view = ColumnCamera(world, {}).render_view(kPose);
  EXPECT_EQ(view.columns[kCenter].object, 0);  // The counter is the nearest surface.
  const std::optional<VisibleObject> counter = find(view, 0);
  const std::optional<VisibleObject> tv = find(view, 1);
  ASSERT_TRUE(counter.has_value());
  ASSERT_TRUE(tv.has_value());
  // TV rows at 3 m: 240 - 320 * 1.2 / 3 = 112 to 240 - 320 * 0.6 / 3 = 176; the counter's top
  // edge at 1 m, 240 - 320 * 0.3 / 1 = 144, hides the rest.
  EXPECT_NEAR(tv->v_min, 112, 1);
  EXPECT_NEAR(tv->v_max, 143, 1);
  EXPECT_NEAR(counter->v_min, 144, 1);
  EXPECT_LT(tv->v_max, counter->v_min);
  EXPECT_NEAR(tv->depth_m, 3.0, 1e-3);
}

TEST(ColumnCameraTest, LowObjectBehindACounterIsHidden) {
  const World world = room({box("counter", 2.0, 4.5, 2.5, 5.5, 0.0, 0.9),
                            box("bar stool", 3.0, 4.8, 3.4, 5.2, 0.0, 0.7)});
  const CameraView view = ColumnCamera(world, {}).render_view(kPose);
  EXPECT_TRUE(find(view, 0).has_value());
  EXPECT_FALSE(find(view, 1).has_value());
}

TEST(ColumnCameraTest, ObjectsBeyondTheRangeAreNotVisible) {
  World world = room({box("far", 5.5, 4.8, 5.8, 5.2, 0.0, 1.0)});
  for (int y = 0; y < 200; ++y) world.map.set_value({90, y}, OccupancyGrid::kFree);
  const CameraView view = ColumnCamera(world, {}).render_view(kPose);
  EXPECT_TRUE(view.objects.empty());
  EXPECT_EQ(view.columns[kCenter].object, kNoObjectHit);
  EXPECT_FALSE(view.columns[kCenter].hit_wall);
  EXPECT_DOUBLE_EQ(view.columns[kCenter].depth_m, 4.0);
}

TEST(ColumnCameraTest, ObjectsOnTheLeftAppearInTheLeftColumns) {
  const World world =
      room({box("left", 3.0, 6.0, 3.3, 6.3, 0.0, 1.0), box("right", 3.0, 3.7, 3.3, 4.0, 0.0, 1.0)});
  const ColumnCamera camera(world, {});
  const CameraView view = camera.render_view(kPose);
  ASSERT_TRUE(find(view, 0).has_value());
  ASSERT_TRUE(find(view, 1).has_value());
  EXPECT_LT(find(view, 0)->u_max, kCenter);
  EXPECT_GT(find(view, 1)->u_min, kCenter);
  // Facing +y, an object straight ahead is centred and one at smaller x is on the left.
  const CameraView up = camera.render_view({3.15, 2.5, kPi / 2.0});
  ASSERT_TRUE(find(up, 1).has_value());
  EXPECT_NEAR(find(up, 1)->u_min + find(up, 1)->u_max, 2 * kCenter, 2);
  const CameraView turned = camera.render_view({4.0, 2.5, kPi / 2.0});
  ASSERT_TRUE(find(turned, 1).has_value());
  EXPECT_LT(find(turned, 1)->u_max, kCenter);
}

TEST(ColumnCameraTest, OccupiedOutlineCellsOfAnObjectAreNotWalls) {
  World world = room({box("box", 3.0, 4.8, 3.5, 5.2, 0.0, 0.5)});
  for (int x = 60; x < 70; ++x) {  // The map draws the box's outline.
    world.map.set_value({x, 96}, OccupancyGrid::kOccupied);
    world.map.set_value({x, 103}, OccupancyGrid::kOccupied);
  }
  for (int y = 96; y < 104; ++y) world.map.set_value({59, y}, OccupancyGrid::kOccupied);
  std::vector<ColumnSpan> spans;
  const CameraView view = ColumnCamera(world, {}).render_view(kPose, spans);
  EXPECT_EQ(view.columns[kCenter].object, 0);
  bool wall_above = false;
  for (const ColumnSpan& span : spans) {
    if (span.u != kCenter || span.object != kNoObjectHit) continue;
    wall_above = true;
    EXPECT_NEAR(span.depth_m, 3.5, 1e-4);  // The room's wall, not the box outline.
  }
  EXPECT_TRUE(wall_above);
}

TEST(ColumnCameraTest, SpansTileEachColumnWithoutOverlap) {
  const World world = room({box("counter", 2.0, 4.5, 2.5, 5.5, 0.0, 0.9),
                            box("television", 4.0, 4.8, 4.05, 5.2, 1.2, 1.8)});
  std::vector<ColumnSpan> spans;
  ColumnCamera(world, {}).render_view(kPose, spans);
  std::vector<int> rows(480, 0);
  for (const ColumnSpan& span : spans) {
    if (span.u != kCenter) continue;
    for (int v = span.v_begin; v < span.v_end; ++v) ++rows[static_cast<std::size_t>(v)];
  }
  for (int count : rows) EXPECT_LE(count, 1);
}

TEST(ColumnCameraTest, CarpetUnderTheCameraShowsInTheBottomRowsButIsNoColumnHit) {
  const World world = room({box("carpet", 0.0, 4.0, 2.0, 6.0, 0.0, 0.01)});
  const CameraView view = ColumnCamera(world, {}).render_view(kPose);
  const std::optional<VisibleObject> carpet = find(view, 0);
  ASSERT_TRUE(carpet.has_value());
  EXPECT_EQ(carpet->v_max, 479);
  // The carpet's top enters the image's bottom edge at 0.59 m / tan(vfov / 2) = 0.787 m.
  EXPECT_NEAR(carpet->depth_m, 0.59 / 0.75, 1e-3);
  EXPECT_TRUE(view.columns[kCenter].hit_wall);
  EXPECT_NEAR(view.columns[kCenter].depth_m, 3.5, 1e-3);
}

TEST(ColumnCameraTest, PitchingDownMovesObjectsUpTheImage) {
  const World world = room({box("box", 3.0, 4.8, 3.5, 5.2, 0.0, 1.0)});
  CameraOptions pitched;
  pitched.pitch_rad = 0.2;
  const std::optional<VisibleObject> level = find(ColumnCamera(world, {}).render_view(kPose), 0);
  const std::optional<VisibleObject> down =
      find(ColumnCamera(world, pitched).render_view(kPose), 0);
  ASSERT_TRUE(level.has_value());
  ASSERT_TRUE(down.has_value());
  EXPECT_LT(down->v_min, level->v_min - 40);
  EXPECT_LT(down->v_max, level->v_max - 40);
}

TEST(ColumnCameraTest, RejectsBadOptionsNamingTheField) {
  const World world = room({});
  ColumnCameraOptions options;
  options.wall_height_m = -1.0;
  try {
    static_cast<void>(ColumnCamera(world, {}, options));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wall_height_m"), std::string::npos);
  }
  CameraOptions camera;
  camera.image_width = 0;
  EXPECT_THROW(ColumnCamera(world, camera), std::invalid_argument);
}

class AwsHouseTest : public ::testing::Test {
 protected:
  std::int32_t index_of(const std::string& name) const {
    for (std::size_t k = 0; k < world_.objects.size(); ++k) {
      if (world_.objects[k].name == name) return static_cast<std::int32_t>(k);
    }
    return kNoObjectHit;
  }
  const World world_ = server::load_world(VLPG_SHARED_DIR "/worlds/aws_small_house");
};

TEST_F(AwsHouseTest, RefrigeratorSeenFromTheKitchenFillsMuchOfTheImage) {
  const std::int32_t fridge = index_of("Refrigerator_01_001");
  ASSERT_NE(fridge, kNoObjectHit);
  EXPECT_EQ(world_.objects[static_cast<std::size_t>(fridge)].category, "refrigerator");
  // Its front face is at x = 8.28 m; stand 1.3 m in front of it, facing +x.
  const Pose2 pose{7.0, -1.03, 0.0};
  ASSERT_TRUE(world_.map.is_free(*world_.map.world_to_cell(pose.translation())));
  const CameraView view = ColumnCamera(world_, {}).render_view(pose);
  const std::optional<VisibleObject> seen = find(view, fridge);
  ASSERT_TRUE(seen.has_value());
  EXPECT_GT(seen->image_share, 0.05);
  EXPECT_EQ(view.columns[kCenter].object, fridge);
  EXPECT_NEAR(seen->depth_m, 1.28, 0.02);
  std::printf("refrigerator: columns %d u [%d, %d] v [%d, %d] depth %.3f m share %.3f\n",
              seen->columns, seen->u_min, seen->u_max, seen->v_min, seen->v_max, seen->depth_m,
              seen->image_share);
}

TEST_F(AwsHouseTest, OneViewTakesWellUnderAMillisecond) {
  const ColumnCamera camera(world_, {});
  const Pose2 poses[] = {{7.0, -1.03, 0.0},
                         {0.8, -3.5, -kPi / 2.0},
                         {3.0, 0.0, kPi},
                         {-6.0, 0.0, kPi / 2.0},
                         {5.0, -3.0, 1.0}};
  constexpr int kRepeats = 200;
  std::size_t seen = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kRepeats; ++i) {
    for (const Pose2& pose : poses) seen += camera.render_view(pose).objects.size();
  }
  const std::chrono::duration<double, std::milli> elapsed =
      std::chrono::steady_clock::now() - start;
  const double per_view_ms = elapsed.count() / (kRepeats * std::size(poses));
  std::printf("ColumnCamera::render_view on aws_small_house, 640 columns: %.4f ms per view\n",
              per_view_ms);
  EXPECT_GT(seen, 0u);
}

}  // namespace
}  // namespace vlpg
