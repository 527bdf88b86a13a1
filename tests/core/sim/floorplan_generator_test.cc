#include "core/sim/floorplan_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "core/sim/reachable_cells.h"
#include "core/sim/world_rasterizer.h"

namespace vlpg {
namespace {

// Seeds of both splits: training below 1000, held out from 1000.
const std::uint64_t kSeeds[] = {0, 1, 2, 3, 7, 14, 42, 99, 1000, 1001, 1005, 1017};

bool same_geometry(const WorldGeometry& a, const WorldGeometry& b) {
  if (a.walls.size() != b.walls.size() || a.objects.size() != b.objects.size()) return false;
  for (std::size_t i = 0; i < a.walls.size(); ++i) {
    if (a.walls[i].from != b.walls[i].from || a.walls[i].to != b.walls[i].to) return false;
  }
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectBox& x = a.objects[i];
    const ObjectBox& y = b.objects[i];
    if (x.name != y.name || x.pose != y.pose || x.width_m != y.width_m || x.z_max != y.z_max) {
      return false;
    }
  }
  return true;
}

TEST(FloorplanGeneratorTest, SameSeedSamePlanOtherSeedOtherPlan) {
  const Floorplan a = generate_floorplan(1003, "a");
  const Floorplan b = generate_floorplan(1003, "a");
  EXPECT_TRUE(same_geometry(a.geometry, b.geometry));
  EXPECT_EQ(a.start, b.start);
  EXPECT_FALSE(same_geometry(a.geometry, generate_floorplan(1004, "a").geometry));
  EXPECT_EQ(a.geometry.name, "a");
}

TEST(FloorplanGeneratorTest, EveryRoomHasCellsTheRobotReachesFromTheStart) {
  for (const std::uint64_t seed : kSeeds) {
    const Floorplan plan = generate_floorplan(seed, "w");
    const World world = rasterize_world(plan.geometry, {});
    const std::vector<std::uint8_t> reached = reachable_cells(world.map, plan.start, 0.2);
    ASSERT_GE(plan.rooms.size(), 3u) << "seed " << seed;
    for (const FloorplanRoom& room : plan.rooms) {
      const Rect& in = room.interior;
      const std::vector<Eigen::Vector2d> corners = {
          in.min, {in.max.x(), in.min.y()}, in.max, {in.min.x(), in.max.y()}};
      int reachable = 0;
      for (const CellIndex c : polygon_cells(world.map, corners)) {
        reachable += reached[static_cast<std::size_t>(world.map.linear_index(c))];
      }
      // At least a square metre of every room: more than a door's threshold.
      EXPECT_GE(reachable * world.map.cell_area(), 1.0) << "seed " << seed << " " << room.name;
    }
  }
}

TEST(FloorplanGeneratorTest, ObjectsLieInsideTheirRoomsAndNamesAreUnique) {
  for (const std::uint64_t seed : kSeeds) {
    const Floorplan plan = generate_floorplan(seed, "w");
    ASSERT_EQ(plan.room_of_object.size(), plan.geometry.objects.size());
    std::set<std::string> names;
    for (std::size_t i = 0; i < plan.geometry.objects.size(); ++i) {
      const ObjectBox& box = plan.geometry.objects[i];
      EXPECT_TRUE(names.insert(box.name).second) << box.name;
      const Rect& in = plan.rooms[static_cast<std::size_t>(plan.room_of_object[i])].interior;
      for (const Eigen::Vector2d& p : box_footprint(box.pose, box.width_m, box.depth_m)) {
        EXPECT_LE(p.x(), in.max.x() + 1e-9) << "seed " << seed << " " << box.name;
        EXPECT_LE(p.y(), in.max.y() + 1e-9);
        EXPECT_GE(p.x(), in.min.x() - 1e-9);
        EXPECT_GE(p.y(), in.min.y() - 1e-9);
      }
      EXPECT_GT(box.z_max, box.z_min) << box.name;
      EXPECT_LT(box.z_max, 2.5) << box.name;  // Below the ceiling.
    }
  }
}

TEST(FloorplanGeneratorTest, SmallObjectsStandOnWhatHoldsThem) {
  const Floorplan plan = generate_floorplan(1001, "w");
  int small = 0;
  for (const ObjectBox& box : plan.geometry.objects) {
    if (box.z_min < 0.3 || box.z_min > 2.0 || box.width_m > 0.6) continue;
    const Eigen::Vector2d c = box.pose.translation();
    bool supported = false;
    for (const ObjectBox& under : plan.geometry.objects) {
      const auto f = box_footprint(under.pose, under.width_m, under.depth_m);
      const Rect r{f[0].cwiseMin(f[2]), f[0].cwiseMax(f[2])};
      supported = supported || (std::abs(under.z_max - box.z_min) < 1e-9 && r.contains(c));
    }
    // Wall-mounted pieces (a towel rack, a mirror) hang; everything else stands on something.
    if (box.depth_m > 0.1) {
      EXPECT_TRUE(supported) << box.name;
      ++small;
    }
  }
  EXPECT_GT(small, 0);
}

TEST(FloorplanGeneratorTest, NothingOnTheFloorInFrontOfADoor) {
  for (const std::uint64_t seed : kSeeds) {
    const Floorplan plan = generate_floorplan(seed, "w");
    for (const FloorplanDoor& d : plan.doors) {
      for (const ObjectBox& box : plan.geometry.objects) {
        if (box.z_min >= 0.3) continue;
        const auto f = box_footprint(box.pose, box.width_m, box.depth_m);
        const Rect r{f[0].cwiseMin(f[2]), f[0].cwiseMax(f[2])};
        EXPECT_FALSE(r.contains(d.centre)) << "seed " << seed << " " << box.name;
      }
    }
  }
}

TEST(FloorplanGeneratorTest, RejectsOptionsOutOfRange) {
  FloorplanOptions bad;
  bad.max_house_width_m = bad.min_house_width_m - 1.0;
  EXPECT_THROW(generate_floorplan(1, "w", bad), std::invalid_argument);
  FloorplanOptions narrow;
  narrow.min_door_m = 0.3;  // Narrower than the robot.
  EXPECT_THROW(generate_floorplan(1, "w", narrow), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
