// GoalNavigator closed loop with the simulated robot on both shipped worlds: goals are reached
// within the position AND heading tolerances, a turn in place at the goal is not "stuck", and a
// robot that cannot turn fails with a reason.

#include "core/nav/goal_navigator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "core/map/distance_field.h"
#include "core/sim/simulated_robot.h"
#include "server/world/world_json.h"

namespace vlpg {
namespace {

constexpr double kMaxGoalTimeS = 120.0;

struct Drive {
  GoalStatus status = GoalStatus::kIdle;
  bool came_to_position = false;  // Within the position tolerance at some cycle.
  double seconds = 0.0;
  int stuck_replans = 0;
};

// Ticks 'navigator' and steps 'robot' until the goal is no longer active or kMaxGoalTimeS.
Drive drive(GoalNavigator& navigator, SimulatedRobot& robot, const Pose2& goal) {
  Drive d;
  const double start_s = robot.now_s();
  if (!navigator.start(goal)) return {navigator.status(), false, 0.0, 0};
  while (robot.now_s() - start_s < kMaxGoalTimeS) {
    const UnicycleState state = robot.state();
    d.came_to_position = d.came_to_position || distance(state.pose, goal) <=
                                                   navigator.options().follower.goal_tolerance_m;
    const GoalNavigatorStep step = navigator.tick(state);
    d.stuck_replans += step.stuck_replanned ? 1 : 0;
    if (step.status != GoalStatus::kActive) break;
    robot.step();
  }
  robot.stop();
  d.status = navigator.status();
  d.seconds = robot.now_s() - start_s;
  return d;
}

struct ShippedWorld {
  std::string name;
  std::string dir;
  Pose2 start;
};

class GoalNavigatorWorldTest : public ::testing::TestWithParam<ShippedWorld> {};

TEST_P(GoalNavigatorWorldTest, GoalsWhosePositionIsReachedEndFacingTheirHeading) {
  const ShippedWorld& w = GetParam();
  const World world = server::load_world(w.dir);
  const DistanceField field(world.map, DistanceFieldOptions{});
  SimulatedRobotOptions robot_options;
  robot_options.frame_pixels = false;
  SimulatedRobot robot(world, w.start, robot_options);
  GoalNavigator navigator(robot, GoalNavigatorOptions{});
  const GoalNavigatorOptions& o = navigator.options();

  std::mt19937_64 rng(18);
  std::uniform_int_distribution<int> cx(0, world.map.width() - 1);
  std::uniform_int_distribution<int> cy(0, world.map.height() - 1);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  int reached = 0;
  int goals = 0;
  while (goals < 6) {
    const CellIndex c{cx(rng), cy(rng)};
    const Eigen::Vector2d p = world.map.cell_center(c);
    const double from_robot = (p - robot.state().pose.translation()).norm();
    if (!world.map.is_free(c) || field.at(c) < 0.5 || from_robot < 1.5 || from_robot > 6.0) {
      continue;
    }
    ++goals;
    const Pose2 goal{p.x(), p.y(), heading(rng)};
    const Drive d = drive(navigator, robot, goal);
    const Pose2 end = robot.true_pose();
    const double heading_off = std::abs(angle_difference(end.theta, goal.theta));
    std::printf("[ %s ] goal %s: %s after %.1f s, %.2f m / %.1f deg off, %d stuck replans %s\n",
                w.name.c_str(), std::to_string(goals).c_str(),
                d.status == GoalStatus::kReached ? "reached" : "not reached", d.seconds,
                distance(end, goal), rad_to_deg(heading_off), d.stuck_replans,
                navigator.failure_reason().c_str());
    if (d.came_to_position) {
      EXPECT_EQ(d.status, GoalStatus::kReached) << navigator.failure_reason();
    }
    if (d.status == GoalStatus::kReached) {
      ++reached;
      EXPECT_LE(distance(end, goal), o.follower.goal_tolerance_m + 1e-9);
      EXPECT_LE(heading_off, o.follower.goal_heading_tolerance_rad + 1e-9);
    } else {
      EXPECT_FALSE(navigator.failure_reason().empty());
    }
  }
  EXPECT_GE(reached, 5) << "of " << goals << " goals";
  EXPECT_EQ(robot.collisions(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    ShippedWorlds, GoalNavigatorWorldTest,
    ::testing::Values(
        ShippedWorld{"default", VLPG_SOURCE_DIR "/server/worlds/two_bedroom_house", {1.5, 6.2, 0}},
        ShippedWorld{"aws", std::string(VLPG_SHARED_DIR) + "/worlds/aws_small_house", {0, 0, 0}}),
    [](const ::testing::TestParamInfo<ShippedWorld>& world) { return world.param.name; });

// A goal at the robot's own position, facing back: only a turn in place reaches it. With a
// stuck timeout shorter than the turn, progress in heading must count, or it fails as stuck.
TEST(GoalNavigatorTest, TurningInPlaceAtTheGoalIsProgressNotStuck) {
  const World world = server::load_world(VLPG_SOURCE_DIR "/server/worlds/two_bedroom_house");
  SimulatedRobot robot(world, {1.5, 6.2, 0.0}, SimulatedRobotOptions{});
  GoalNavigatorOptions options;
  options.stuck_timeout_s = 1.0;  // A half turn at <= 1 rad/s takes over 3 s.
  options.stuck_replans = 0;
  GoalNavigator navigator(robot, options);
  const Drive d = drive(navigator, robot, {1.55, 6.2, 3.0});
  EXPECT_EQ(d.status, GoalStatus::kReached) << navigator.failure_reason();
  EXPECT_GT(d.seconds, 3.0);
  EXPECT_LE(std::abs(angle_difference(robot.true_pose().theta, 3.0)),
            options.follower.goal_heading_tolerance_rad);
}

// A robot whose turn commands are lost (a broken motor, a driver that clamps w) and, unless
// it 'drives', its speed commands too.
class NoTurnRobot final : public Robot {
 public:
  NoTurnRobot(SimulatedRobot& robot, bool drives) : robot_(robot), drives_(drives) {}
  RobotCapabilities capabilities() const override { return robot_.capabilities(); }
  double now_s() const override { return robot_.now_s(); }
  UnicycleState state() const override { return robot_.state(); }
  const OccupancyGrid& occupancy() const override { return robot_.occupancy(); }
  std::uint64_t occupancy_version() const override { return robot_.occupancy_version(); }
  RobotObservation observe(std::string_view phrase) override { return robot_.observe(phrase); }
  std::optional<CameraFrame> latest_frame() const override { return robot_.latest_frame(); }
  void command_velocity(const UnicycleCommand& c) override {
    robot_.command_velocity({drives_ ? c.v_mps : 0.0, 0.0});
  }
  void navigate_to(const Pose2& goal) override { robot_.navigate_to(goal); }
  NavigationStatus navigation_status() const override { return robot_.navigation_status(); }
  void stop() override { robot_.stop(); }

 private:
  SimulatedRobot& robot_;
  bool drives_;
};

// Issue 18: from the kitchen corner of the default house (south of the bar stools) to the
// nursery's viewpoint in the hallway the wide path runs west through the living room, first
// away from the goal. Progress is measured along the path, so the detour is not "stuck" (it was
// given up after 10 s, straight-line distance growing, and the nursery never got a view).
TEST(GoalNavigatorTest, ADetourThatLeadsAwayFromTheGoalIsProgressNotStuck) {
  const World world = server::load_world(VLPG_SOURCE_DIR "/server/worlds/two_bedroom_house");
  SimulatedRobotOptions robot_options;
  robot_options.frame_pixels = false;
  SimulatedRobot robot(world, {9.03, 0.97, deg_to_rad(-22.0)}, robot_options);
  GoalNavigatorOptions options;
  options.planning_margin_m = 0.15;  // Exploration's viewpoints: the 0.6 m gaps are planned around.
  options.stuck_replans = 0;         // Exploration's: the first stuck verdict fails the goal.
  GoalNavigator navigator(robot, options);
  const Pose2 goal{8.58, 6.08, deg_to_rad(76.0)};
  const double straight = distance(robot.state().pose, goal);
  const Drive d = drive(navigator, robot, goal);
  EXPECT_EQ(d.status, GoalStatus::kReached) << navigator.failure_reason();
  EXPECT_GT(d.seconds, options.stuck_timeout_s);
  EXPECT_EQ(robot.collisions(), 0);
  std::printf("[ detour ] %.1f m straight, %.1f s driven\n", straight, d.seconds);
}

// A robot that stands still while the navigator replans now and then is stuck, however its
// new paths start (Theta* from the nearest free cell can double back past the robot).
TEST(GoalNavigatorTest, ARobotThatDoesNotMoveIsStuckDespiteReplans) {
  const World world = server::load_world(VLPG_SOURCE_DIR "/server/worlds/two_bedroom_house");
  SimulatedRobot sim(world, {1.5, 6.2, 0.0}, SimulatedRobotOptions{});
  NoTurnRobot robot(sim, /*drives=*/false);
  GoalNavigatorOptions options;
  options.stuck_replans = 0;
  options.replan_period_s = 0.5;
  GoalNavigator navigator(robot, options);
  const Drive d = drive(navigator, sim, {8.0, 6.2, 0.0});
  EXPECT_EQ(d.status, GoalStatus::kFailed);
  EXPECT_EQ(navigator.failure(), GoalFailure::kStuck);
  EXPECT_LT(d.seconds, options.stuck_timeout_s + 1.0);
}

TEST(GoalNavigatorTest, ARobotThatCannotTurnFailsAtTheGoalWithAReason) {
  const World world = server::load_world(VLPG_SOURCE_DIR "/server/worlds/two_bedroom_house");
  SimulatedRobot sim(world, {1.5, 6.2, 0.0}, SimulatedRobotOptions{});
  NoTurnRobot robot(sim, /*drives=*/true);
  GoalNavigatorOptions options;
  options.stuck_timeout_s = 2.0;
  GoalNavigator navigator(robot, options);
  ASSERT_TRUE(navigator.start({1.55, 6.2, 3.0}));
  for (int i = 0; i < 100 && navigator.tick(robot.state()).status == GoalStatus::kActive; ++i) {
    sim.step();
  }
  EXPECT_EQ(navigator.status(), GoalStatus::kFailed);
  EXPECT_EQ(navigator.failure(), GoalFailure::kCannotTurn);
  EXPECT_NE(navigator.failure_reason().find("did not turn"), std::string::npos)
      << navigator.failure_reason();
}

TEST(GoalNavigatorTest, AnUnreachableGoalFailsToStartWithThePlannersReason) {
  const World world = server::load_world(VLPG_SOURCE_DIR "/server/worlds/two_bedroom_house");
  SimulatedRobot robot(world, {1.5, 6.2, 0.0}, SimulatedRobotOptions{});
  GoalNavigator navigator(robot, GoalNavigatorOptions{});
  EXPECT_FALSE(navigator.start({-50.0, -50.0, 0.0}));  // Outside the map.
  EXPECT_EQ(navigator.status(), GoalStatus::kFailed);
  EXPECT_EQ(navigator.failure(), GoalFailure::kNoPath);
  EXPECT_FALSE(navigator.failure_reason().empty());
}

TEST(GoalNavigatorTest, RejectsBadOptions) {
  const World world = server::load_world(VLPG_SOURCE_DIR "/server/worlds/two_bedroom_house");
  SimulatedRobot robot(world, {1.5, 6.2, 0.0}, SimulatedRobotOptions{});
  GoalNavigatorOptions bad;
  bad.stuck_progress_rad = 0.0;
  EXPECT_THROW(GoalNavigator(robot, bad), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
