#include "core/planning/local/waypoint_follower.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/geometry/angle.h"
#include "core/map/map_io.h"
#include "core/planning/unicycle.h"

namespace vlpg {
namespace {

constexpr double kCycle = 0.1;  // Control period of the simulated loop, s.

struct Drive {
  UnicycleState state;
  double min_clearance_m = std::numeric_limits<double>::infinity();
  int cycles = 0;
  bool reached = false;
  std::size_t last_active = 0;
};

// Budgets bounded by evaluations only, so that the tests do not depend on the machine's load.
WaypointFollowerOptions deterministic_options() {
  WaypointFollowerOptions options;
  options.planner.optimizer.time_budget_s = 10.0;
  return options;
}

// Closes the loop: each cycle executes the first command of the plan for one period.
Drive drive(WaypointFollower& follower, const DistanceField& field, const Pose2& start,
            int max_cycles) {
  Drive d;
  d.state = {start, 0.0, 0.0};
  for (; d.cycles < max_cycles; ++d.cycles) {
    const WaypointFollowerStep step = follower.step(d.state, field);
    d.last_active = step.active_waypoint;
    if (step.goal_reached) {
      d.reached = true;
      break;
    }
    d.state = step_unicycle(d.state, step.command, kCycle);
    d.min_clearance_m = std::min(d.min_clearance_m, field.interpolate(d.state.pose.translation()));
  }
  return d;
}

void expect_at(const Drive& d, const Pose2& goal, double radius_m) {
  EXPECT_TRUE(d.reached) << "after " << d.cycles << " cycles at " << d.state.pose.x << ", "
                         << d.state.pose.y << ", " << d.state.pose.theta;
  EXPECT_LT(distance(d.state.pose, goal), 0.15);
  EXPECT_LT(std::abs(angle_difference(d.state.pose.theta, goal.theta)), deg_to_rad(10.0));
  EXPECT_GT(d.min_clearance_m, radius_m);
}

// An 8 m x 5 m room, 0.05 m cells, walled, split at x = 4 m by a wall with a 0.9 m doorway
// centred at y = 2.5 m.
OccupancyGrid doorway_map() {
  OccupancyGrid grid = OccupancyGrid::filled(160, 100, 0.05, {}, OccupancyGrid::kFree);
  for (int x = 0; x < 160; ++x) {
    grid.set_value({x, 0}, OccupancyGrid::kOccupied);
    grid.set_value({x, 99}, OccupancyGrid::kOccupied);
  }
  for (int y = 0; y < 100; ++y) {
    grid.set_value({0, y}, OccupancyGrid::kOccupied);
    grid.set_value({159, y}, OccupancyGrid::kOccupied);
    if (y < 41 || y > 58) grid.set_value({80, y}, OccupancyGrid::kOccupied);
  }
  return grid;
}

TEST(WaypointFollowerTest, DrivesThroughADoorwayToTheGoalPose) {
  const OccupancyGrid grid = doorway_map();
  const DistanceField field(grid, {});
  const Pose2 start{1.5, 1.0, 0.0};
  const Pose2 goal{6.5, 4.0, 0.0};
  // What Theta* returns on this map: start, the doorway, the goal.
  WaypointFollower follower({start, {4.0, 2.5, 0.0}, goal}, deterministic_options());
  const Drive d = drive(follower, field, start, 600);
  expect_at(d, goal, 0.2);
  EXPECT_EQ(d.last_active, 2u);
  EXPECT_GT(d.state.pose.x, 4.0);
}

TEST(WaypointFollowerTest, FollowsWaypointsInTheAwsHouse) {
  const OccupancyGrid grid =
      load_map_server_yaml(std::string(VLPG_SHARED_DIR) + "/worlds/aws_small_house/map.yaml");
  const DistanceField field(grid, {});
  // Two free points of the same room with a Theta*-like bend between them.
  const Pose2 start{3.5, -3.5, 0.0};
  const Pose2 goal{6.5, -1.0, kPi / 2};
  ASSERT_GT(field.interpolate(start.translation()), 0.6);
  ASSERT_GT(field.interpolate(goal.translation()), 0.6);
  WaypointFollower follower({start, {6.0, -3.25, 0.0}, goal}, deterministic_options());
  const Drive d = drive(follower, field, start, 600);
  expect_at(d, goal, 0.2);
}

TEST(WaypointFollowerTest, ReachesAGoalBehindTheRobotWithItsHeading) {
  OccupancyGrid grid = OccupancyGrid::filled(120, 120, 0.05, {}, OccupancyGrid::kFree);
  for (int i = 0; i < 120; ++i) {
    grid.set_value({i, 0}, OccupancyGrid::kOccupied);
    grid.set_value({i, 119}, OccupancyGrid::kOccupied);
    grid.set_value({0, i}, OccupancyGrid::kOccupied);
    grid.set_value({119, i}, OccupancyGrid::kOccupied);
  }
  const DistanceField field(grid, {});
  const Pose2 start{3.0, 3.0, 0.0};
  const Pose2 goal{2.0, 3.5, -kPi / 2};
  WaypointFollower follower({goal}, deterministic_options());
  const Drive d = drive(follower, field, start, 600);
  expect_at(d, goal, 0.2);
}

TEST(WaypointFollowerTest, StopsAtTheGoalAndAdvancesPastReachedWaypoints) {
  const OccupancyGrid grid = doorway_map();
  const DistanceField field(grid, {});
  const Pose2 goal{2.0, 2.0, 0.3};
  WaypointFollower follower({{1.0, 1.0, 0.0}, {1.5, 1.5, 0.0}, goal}, deterministic_options());
  const WaypointFollowerStep at_goal = follower.step({goal, 0.0, 0.0}, field);
  EXPECT_TRUE(at_goal.goal_reached);
  EXPECT_EQ(at_goal.active_waypoint, 2u);
  EXPECT_EQ(at_goal.command.v_mps, 0.0);
  EXPECT_FALSE(at_goal.plan.has_value());
  WaypointFollower fresh({{1.0, 1.0, 0.0}, {3.0, 1.0, 0.0}, {3.0, 3.0, 0.0}},
                         deterministic_options());
  const WaypointFollowerStep first = fresh.step({{1.0, 1.0, 0.0}, 0.0, 0.0}, field);
  EXPECT_FALSE(first.goal_reached);
  EXPECT_EQ(first.active_waypoint, 1u);  // The start waypoint is reached already.
  ASSERT_TRUE(first.plan.has_value());
}

TEST(WaypointFollowerTest, RejectsBadInput) {
  EXPECT_THROW(WaypointFollower({}, {}), std::invalid_argument);
  EXPECT_THROW(WaypointFollower({{std::nan(""), 0.0, 0.0}}, {}), std::invalid_argument);
  WaypointFollowerOptions options;
  options.goal_tolerance_m = 0.0;
  try {
    WaypointFollower follower({{1.0, 1.0, 0.0}}, options);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("goal_tolerance_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vlpg
