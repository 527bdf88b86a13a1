// Room-to-room navigation with the real planners: Theta* on a Costmap of the AWS small house,
// then the WaypointFollower (MPEPC local planner) driving a simulated unicycle along its
// waypoints, one step_unicycle per control cycle.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/pose2.h"
#include "core/map/distance_field.h"
#include "core/map/map_io.h"
#include "core/map/occupancy_grid.h"
#include "core/planning/costmap.h"
#include "core/planning/global/theta_star.h"
#include "core/planning/local/waypoint_follower.h"
#include "core/planning/path.h"
#include "core/planning/unicycle.h"
#include "core/planning/unicycle_state.h"

namespace vlpg {
namespace {

constexpr double kCycleS = 0.1;          // Control period of the simulated loop, s.
constexpr double kMaxSimTimeS = 150.0;   // The drive fails beyond this much simulated time, s.
constexpr double kMaxLengthRatio = 1.5;  // Driven length over Theta*'s, at most.

// A start and a goal pose in different rooms of the AWS small house, joined only through an
// opening in a wall, at least 5 m apart and 0.3 m clear of obstacles.
struct Route {
  std::string name;
  Pose2 start;
  Pose2 goal;
};

// Names the route in gtest's listing instead of dumping its bytes.
void PrintTo(const Route& route, std::ostream* os) { *os << route.name; }

std::vector<Route> house_routes() {
  return {
      // West living room, facing north, to the north room: the wall at x = -2.5 m runs from
      // y = 0.6 m up to the north wall, so the path dips south through the opening.
      {"WestRoomToNorthRoom", {-4.0, 1.5, kPi / 2}, {1.5, 4.0, 0.0}},
      // South-west corner of the west room, past the wall stubs on both sides of the hall, to
      // the east room.
      {"WestRoomToEastRoom", {-5.5, -3.5, 0.0}, {7.5, -1.0, kPi / 2}},
      // East room, facing west, to the north room: around the wall at x = 4.6 m that closes the
      // east room north of y = 2 m.
      {"EastRoomToNorthRoom", {7.5, 2.5, kPi}, {2.0, 4.5, kPi}},
  };
}

// Budgets bounded by evaluations only (the wall-clock budget is far above what they take), so
// that the drive is deterministic however loaded the machine is.
WaypointFollowerOptions deterministic_options() {
  WaypointFollowerOptions options;
  options.planner.optimizer.time_budget_s = 1.0;
  return options;
}

// Theta* with its defaults. The default cost_weight (3) was set by this test: with 1 the path to
// the north room rounds the end of the wall at x = -2.5 m 0.335 m from it, where the local
// planner's collision risk (pose_sigma 0.05 m, compounded per sample) outweighs the progress and
// the robot stops 0.39 m from the corner for good; with 3 waypoints keep >= 0.55 m off obstacles.
GridSearchOptions theta_star_options() { return {}; }

struct Drive {
  UnicycleState state;
  bool reached = false;
  int cycles = 0;
  double driven_m = 0.0;
  double min_clearance_m = std::numeric_limits<double>::infinity();
  double planning_s = 0.0;  // Wall time spent in WaypointFollower::step, s.
};

// Closes the loop from rest at 'start': each cycle executes the follower's command for one period.
Drive drive(WaypointFollower& follower, const DistanceField& field, const Pose2& start) {
  using Clock = std::chrono::steady_clock;
  Drive d;
  d.state = {start, 0.0, 0.0};
  d.min_clearance_m = field.interpolate(start.translation());
  const int max_cycles = static_cast<int>(std::lround(kMaxSimTimeS / kCycleS));
  for (; d.cycles < max_cycles; ++d.cycles) {
    const Clock::time_point before = Clock::now();
    const WaypointFollowerStep step = follower.step(d.state, field);
    d.planning_s += std::chrono::duration<double>(Clock::now() - before).count();
    if (step.goal_reached) {
      d.reached = true;
      break;
    }
    const UnicycleState next = step_unicycle(d.state, step.command, kCycleS);
    d.driven_m += distance(d.state.pose, next.pose);
    d.state = next;
    d.min_clearance_m = std::min(d.min_clearance_m, field.interpolate(d.state.pose.translation()));
  }
  return d;
}

std::string route_name(const ::testing::TestParamInfo<Route>& route) { return route.param.name; }

class NavigationIntegrationTest : public ::testing::TestWithParam<Route> {
 protected:
  const OccupancyGrid grid_ =
      load_map_server_yaml(std::string(VLPG_SHARED_DIR) + "/worlds/aws_small_house/map.yaml");
  const DistanceField field_{grid_, {}};
};

TEST_P(NavigationIntegrationTest, ThetaStarAndTheFollowerReachTheGoalPose) {
  const Route& route = GetParam();
  const WaypointFollowerOptions options = deterministic_options();
  const double radius_m = options.planner.limits.radius_m;
  ASSERT_GE(field_.interpolate(route.start.translation()), 0.3);
  ASSERT_GE(field_.interpolate(route.goal.translation()), 0.3);
  ASSERT_GE(distance(route.start, route.goal), 5.0);

  CostmapOptions costmap_options;
  costmap_options.robot_radius_m = radius_m;
  const Costmap costmap(grid_, field_, costmap_options);
  ThetaStar theta_star(costmap, theta_star_options());
  const Path path = theta_star.plan(route.start, route.goal);
  ASSERT_GE(path.waypoints.size(), 3u) << "no doorway on the way";

  WaypointFollower follower(path.waypoints, options);
  const Drive d = drive(follower, field_, route.start);
  const double sim_time_s = d.cycles * kCycleS;
  std::printf(
      "[ %s ] Theta* %.2f m over %zu waypoints; driven %.2f m in %.1f s sim (%d cycles), "
      "final error %.3f m / %.2f deg, min clearance %.3f m, mean planning %.1f ms/cycle\n",
      route.name.c_str(), path.length_m(), path.waypoints.size(), d.driven_m, sim_time_s, d.cycles,
      distance(d.state.pose, route.goal),
      rad_to_deg(std::abs(angle_difference(d.state.pose.theta, route.goal.theta))),
      d.min_clearance_m, 1e3 * d.planning_s / std::max(d.cycles, 1));

  EXPECT_TRUE(d.reached) << "after " << sim_time_s << " s at " << d.state.pose.x << ", "
                         << d.state.pose.y << ", " << d.state.pose.theta;
  EXPECT_LE(distance(d.state.pose, route.goal), options.goal_tolerance_m);
  EXPECT_LE(std::abs(angle_difference(d.state.pose.theta, route.goal.theta)),
            options.goal_heading_tolerance_rad);
  EXPECT_GE(d.min_clearance_m, radius_m - 0.5 * grid_.resolution());
  EXPECT_LE(d.driven_m, kMaxLengthRatio * path.length_m());
}

INSTANTIATE_TEST_SUITE_P(AwsSmallHouse, NavigationIntegrationTest,
                         ::testing::ValuesIn(house_routes()), route_name);

}  // namespace
}  // namespace vlpg
