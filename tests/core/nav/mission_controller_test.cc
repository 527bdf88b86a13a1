// The mission controller closed loop (paper Fig. 1-a) in the shipped two-bedroom house with the
// simulated robot: a VLPG from a lattice survey, then missions that must find and centre their
// object, cancel, time out, and report every transition as an event.

#include "core/nav/mission_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/eval/ground_truth.h"
#include "core/geometry/angle.h"
#include "core/sim/column_camera.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/simulated_robot.h"
#include "tests/core/surveyed_house.h"

namespace vlpg {
namespace {

using House = testing::SurveyedHouse;
constexpr Pose2 kStart = House::kStart;

class MissionControllerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { house_ = new House(); }
  static void TearDownTestSuite() {
    delete house_;
    house_ = nullptr;
  }

  struct Run {
    MissionResult result;
    std::vector<MissionEvent> events;
    Pose2 true_pose;
    GroundTruthScore truth;
    bool robot_at_rest = false;
  };

  // Runs a mission for 'object' to its end (or 'cancel_after' ticks, then cancel()).
  static Run run(const std::string& object, const MissionOptions& options, int cancel_after = -1) {
    SimulatedRobot robot(house_->world, kStart, SimulatedRobotOptions{});
    Run r;
    MissionController controller({&house_->graph, &house_->world.map, &house_->encoder}, robot,
                                 object, options,
                                 [&r](const MissionEvent& e) { r.events.push_back(e); });
    controller.start();
    for (int tick = 0; controller.tick(); ++tick) {
      if (tick == cancel_after) controller.cancel("cancelled by the test");
      robot.step();
    }
    robot.step();  // One more period with whatever the end commanded.
    r.result = controller.result();
    r.true_pose = robot.true_pose();
    r.robot_at_rest =
        std::abs(robot.state().v_mps) < 1e-9 && std::abs(robot.state().w_radps) < 1e-9;
    r.truth = score_end_pose(house_->world, robot.camera(), robot.true_pose(), object);
    return r;
  }

  static House* house_;
};

House* MissionControllerTest::house_ = nullptr;

// A robot whose detector reported one box and then stopped: observe() returns that frame's
// observation (same stamp) for every later cycle, as a slow detector does between results.
class FrozenDetectionRobot final : public Robot {
 public:
  explicit FrozenDetectionRobot(SimulatedRobot& robot) : robot_(robot) {}
  RobotCapabilities capabilities() const override { return robot_.capabilities(); }
  double now_s() const override { return robot_.now_s(); }
  UnicycleState state() const override { return robot_.state(); }
  const OccupancyGrid& occupancy() const override { return robot_.occupancy(); }
  std::uint64_t occupancy_version() const override { return robot_.occupancy_version(); }
  RobotObservation observe(std::string_view phrase) override {
    if (frozen_) return *frozen_;
    RobotObservation seen = robot_.observe(phrase);
    if (seen.detection && seen.detection->score >= MissionOptions{}.min_detection_score) {
      frozen_ = seen;
    }
    return seen;
  }
  std::optional<CameraFrame> latest_frame() const override { return robot_.latest_frame(); }
  void command_velocity(const UnicycleCommand& c) override { robot_.command_velocity(c); }
  void navigate_to(const Pose2& goal) override { robot_.navigate_to(goal); }
  NavigationStatus navigation_status() const override { return robot_.navigation_status(); }
  void stop() override { robot_.stop(); }
  bool froze() const { return frozen_.has_value(); }

 private:
  SimulatedRobot& robot_;
  std::optional<RobotObservation> frozen_;
};

// confirm_detections counts camera frames, not control cycles: one frame's box repeated for
// many cycles (a detector slower than the controller) never confirms the object on its own.
TEST_F(MissionControllerTest, OneFramesBoxRepeatedOverCyclesDoesNotConfirm) {
  SimulatedRobot sim(house_->world, kStart, SimulatedRobotOptions{});
  FrozenDetectionRobot robot(sim);
  MissionOptions options;
  options.max_duration_s = 60.0;
  std::vector<MissionEvent> events;
  MissionController controller({&house_->graph, &house_->world.map, &house_->encoder}, robot,
                               "television", options,
                               [&events](const MissionEvent& e) { events.push_back(e); });
  controller.start();
  while (controller.tick()) sim.step();
  ASSERT_TRUE(robot.froze()) << "the television was never in view";
  EXPECT_NE(controller.result().state, MissionState::kSucceeded) << controller.result().reason;
  for (const MissionEvent& e : events) {
    EXPECT_NE(e.phase, MissionPhase::kCenter) << "confirmed on one frame: " << e.message;
  }
}

TEST_F(MissionControllerTest, FindsAndCentresTheTelevision) {
  const Run r = run("television", MissionOptions{});
  EXPECT_EQ(r.result.state, MissionState::kSucceeded) << r.result.reason;
  EXPECT_TRUE(r.truth.success);
  EXPECT_LT(r.truth.angular_error_deg, 10.0);
  ASSERT_TRUE(r.result.detection.has_value());
  const double u = 0.5 * (r.result.detection->u_min + r.result.detection->u_max + 1);
  EXPECT_LT(std::abs(u - 320.0), MissionOptions{}.centred_px + 5.0);
  EXPECT_TRUE(r.robot_at_rest);
  EXPECT_LT(r.result.duration_s, 120.0);
}

TEST_F(MissionControllerTest, EventsAreOrderedAndNameEveryPhase) {
  const Run r = run("oven", MissionOptions{});
  ASSERT_GE(r.events.size(), 4u);
  // Accepting is the caller's: the controller's first event is its query phase, index 0.
  EXPECT_EQ(r.events.front().kind, MissionEventKind::kPhase);
  EXPECT_EQ(r.events.front().phase, MissionPhase::kQuery);
  EXPECT_EQ(r.events.front().index, 0);
  for (std::size_t i = 1; i < r.events.size(); ++i) {
    EXPECT_EQ(r.events[i].index, r.events[i - 1].index + 1);
    EXPECT_GE(r.events[i].stamp_s, r.events[i - 1].stamp_s);
  }
  bool navigated_with_path = false;
  for (const MissionEvent& e : r.events) {
    if (e.kind == MissionEventKind::kPhase && e.phase == MissionPhase::kNavigate) {
      navigated_with_path = e.goal.has_value() && e.path.size() >= 2;
    }
  }
  EXPECT_TRUE(navigated_with_path);
  EXPECT_EQ(r.events.back().kind, end_event(r.result.state));
  // Only the last event carries the result, and it is the controller's own.
  for (std::size_t i = 0; i + 1 < r.events.size(); ++i) EXPECT_FALSE(r.events[i].result);
  ASSERT_TRUE(r.events.back().result.has_value());
  EXPECT_EQ(r.events.back().result->state, r.result.state);
  EXPECT_EQ(r.events.back().result->reason, r.result.reason);
  EXPECT_EQ(r.events.back().result->viewpoints.size(), r.result.viewpoints.size());
  EXPECT_DOUBLE_EQ(r.events.back().result->duration_s, r.result.duration_s);
}

TEST_F(MissionControllerTest, CancelStopsTheRobotAtOnce) {
  const Run r = run("oven", MissionOptions{}, 30);
  EXPECT_EQ(r.result.state, MissionState::kCanceled);
  EXPECT_EQ(r.result.failure, MissionFailure::kCanceled);
  EXPECT_EQ(r.result.reason, "cancelled by the test");
  EXPECT_NEAR(r.result.duration_s, 3.1, 0.11);
  EXPECT_EQ(r.events.back().kind, MissionEventKind::kCanceled);
  ASSERT_TRUE(r.events.back().result.has_value());
  EXPECT_EQ(r.events.back().result->failure, MissionFailure::kCanceled);
}

TEST_F(MissionControllerTest, TimesOutAfterItsDuration) {
  MissionOptions options;
  options.max_duration_s = 2.0;
  const Run r = run("oven", options);
  EXPECT_EQ(r.result.state, MissionState::kAborted);
  EXPECT_EQ(r.result.failure, MissionFailure::kTimeout);
  EXPECT_NEAR(r.result.duration_s, 2.0, 0.11);
}

// Issue 18: a mission that reaches its viewpoint's position also faces it (the VLPG baseline,
// without centering, ends where the navigator stopped it).
TEST_F(MissionControllerTest, WithoutCenteringItEndsFacingTheViewpoint) {
  MissionOptions options;
  options.centering = false;
  options.local_search = false;
  for (const std::string object : {"television", "oven", "couch"}) {
    const Run r = run(object, options);
    ASSERT_FALSE(r.result.viewpoints.empty()) << object;
    const Pose2& viewpoint = r.result.viewpoints.back();
    const WaypointFollowerOptions& tolerance = options.navigation.follower;
    if (distance(r.true_pose, viewpoint) > tolerance.goal_tolerance_m) continue;
    EXPECT_LE(std::abs(angle_difference(r.true_pose.theta, viewpoint.theta)),
              tolerance.goal_heading_tolerance_rad + 1e-9)
        << object << ": " << r.result.reason;
  }
}

TEST_F(MissionControllerTest, WithoutAGraphItAbortsWithAReason) {
  SimulatedRobot robot(house_->world, kStart, SimulatedRobotOptions{});
  const PoseGraph empty(house_->graph.options());
  MissionController controller({&empty, &house_->world.map, &house_->encoder}, robot, "oven",
                               MissionOptions{});
  controller.start();
  EXPECT_FALSE(controller.tick());
  EXPECT_EQ(controller.result().failure, MissionFailure::kNoGraph);
}

TEST_F(MissionControllerTest, RejectsBadOptionsAndEmptyPhrases) {
  SimulatedRobot robot(house_->world, kStart, SimulatedRobotOptions{});
  MissionOptions bad;
  bad.confirm_detections = 0;
  const MissionContext context{&house_->graph, &house_->world.map, &house_->encoder};
  EXPECT_THROW(MissionController(context, robot, "oven", bad), std::invalid_argument);
  EXPECT_THROW(MissionController(context, robot, "", MissionOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
