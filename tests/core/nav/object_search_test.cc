// ObjectSearch over the simulated robot in two rooms joined by a door: the views of the graph
// are marked seen first, so a search whose graph saw the west room looks east and ends sooner
// than one with no graph; and the approach to a detection stands short of what it boxed.

#include "core/nav/object_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/nav/detection_approach.h"
#include "core/sim/simulated_robot.h"

namespace vlpg {
namespace {

constexpr double kCell = 0.05;

// 8 m x 4 m of free floor walled in, split at x = 4 m by a wall with a door at y in [1.5, 2.5].
World two_rooms_with_a_door() {
  World world{OccupancyGrid::filled(160, 80, kCell, Pose2{}, OccupancyGrid::kFree), {}};
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 160; ++x) {
      const bool border = x == 0 || y == 0 || x == 159 || y == 79;
      const bool wall = x == 80 && (y < 30 || y >= 50);
      if (border || wall) world.map.set_value({x, y}, OccupancyGrid::kOccupied);
    }
  }
  return world;
}

// Views all round from a lattice over the west room: what a graph of that room saw.
std::vector<Pose2> west_room_views() {
  std::vector<Pose2> views;
  for (double x = 0.8; x < 3.5; x += 0.8) {
    for (double y = 0.8; y < 3.5; y += 0.8) {
      for (int k = 0; k < 8; ++k) views.push_back({x, y, k * kPi / 4.0});
    }
  }
  return views;
}

struct Searched {
  ExplorationResult result;  // The last round's.
  double robot_time_s = 0.0;
  int rounds = 0;
  bool went_east = false;
  double first_seen_fraction = 0.0;
};

Searched search(const World& world, const std::vector<Pose2>& views) {
  SimulatedRobotOptions ro;
  ro.frame_pixels = false;
  SimulatedRobot robot(world, {1.0, 2.0, 0.0}, ro);
  ObjectSearch s(robot, views, 600.0, ObjectSearchOptions{});
  Searched out;
  out.first_seen_fraction = s.seen_fraction();
  EXPECT_EQ(s.graph_views(), views.size());
  while (s.tick()) {
    robot.step();
    out.went_east = out.went_east || robot.true_pose().x > 4.5;
  }
  out.result = s.result();
  out.robot_time_s = robot.now_s();
  out.rounds = s.rounds();
  return out;
}

TEST(ObjectSearchTest, TheGraphsViewsAreSeenFirstSoItLooksWhereTheyDidNot) {
  const World world = two_rooms_with_a_door();
  const Searched with = search(world, west_room_views());
  const Searched without = search(world, {});
  EXPECT_GT(with.first_seen_fraction, 0.35);  // The west room, about half the floor.
  EXPECT_LT(without.first_seen_fraction, 0.01);
  for (const Searched* s : {&with, &without}) {
    EXPECT_EQ(s->result.stop, ExplorationStop::kNoReachableFrontier) << s->result.reason;
    EXPECT_TRUE(s->went_east);
    EXPECT_GE(s->result.seen_fraction, 0.9);
  }
  EXPECT_LT(with.robot_time_s, without.robot_time_s);
  printf(
      "[ two rooms ] search with the west room's views: %.1f s, %d rounds; without: %.1f s, %d\n",
      with.robot_time_s, with.rounds, without.robot_time_s, without.rounds);
}

TEST(ObjectSearchTest, RejectsNoTimeLeft) {
  const World world = two_rooms_with_a_door();
  SimulatedRobot robot(world, {1.0, 2.0, 0.0}, SimulatedRobotOptions{});
  EXPECT_THROW(ObjectSearch(robot, {}, 0.0, ObjectSearchOptions{}), std::invalid_argument);
  ObjectSearchOptions bad;
  bad.approach_distance_m = 0.0;
  EXPECT_THROW(ObjectSearch(robot, {}, 10.0, bad), std::invalid_argument);
}

TEST(DetectionApproachTest, StandsShortOfTheHitAlongTheBoxsBearing) {
  const World world = two_rooms_with_a_door();
  const CameraModel camera{CameraOptions{}};
  Detection centred;
  centred.u_min = 300;
  centred.u_max = 339;  // Centre column 320: straight ahead.
  // Facing the dividing wall (x = 4 m) 3 m away, below the door.
  const Pose2 a = detection_approach(world.map, {1.0, 0.5, 0.0}, centred, camera, 1.5);
  EXPECT_NEAR(a.x, 4.0 - 1.5, 2.0 * kCell);
  EXPECT_NEAR(a.y, 0.5, 1e-9);
  EXPECT_NEAR(a.theta, 0.0, 1e-9);
  // Nothing within the camera's 4 m through the door: it stands 1.5 m short of the range.
  const Pose2 b = detection_approach(world.map, {1.0, 2.0, 0.0}, centred, camera, 1.5);
  EXPECT_NEAR(b.x, 1.0 + camera.options().max_range_m - 1.5, 1e-9);
  // Nearer than the approach distance: it stays where the camera is, facing the object.
  const Pose2 c = detection_approach(world.map, {3.5, 0.5, 0.0}, centred, camera, 1.5);
  EXPECT_NEAR(c.x, 3.5, 1e-9);
  // A box left of centre is to the left of the heading.
  Detection left = centred;
  left.u_min = 0;
  left.u_max = 39;
  EXPECT_GT(detection_approach(world.map, {1.0, 2.0, 0.0}, left, camera, 1.5).theta, 0.3);
}

}  // namespace
}  // namespace vlpg
