// The search for an object the VLPG does not know, closed loop in the shipped two-bedroom house
// with the simulated robot: a graph from a lattice survey that skipped the nursery (no view of
// it, nor of the teddy bear that is only there), then missions that search where the graph has
// no views and find and centre the bear, end with a reason for an object that is nowhere (or at
// the mission's time limit), and, with the switch off, abort as before.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/eval/ground_truth.h"
#include "core/nav/mission_controller.h"
#include "core/sim/column_camera.h"
#include "core/sim/simulated_robot.h"
#include "tests/core/surveyed_house.h"

namespace vlpg {
namespace {

constexpr Pose2 kStart = testing::SurveyedHouse::kStart;  // In the hallway.
constexpr char kHidden[] = "teddy bear";

bool in_nursery(const Pose2& p) { return p.x > 7.2 && p.y > 6.9; }

// The survey's views the graph keeps: none in the nursery, none elsewhere that sees the bear
// through the door.
bool keeps_no_view_of_the_bear(const World& world, const Pose2& p, const CameraView& view) {
  const bool sees_the_bear =
      std::any_of(view.objects.begin(), view.objects.end(), [&world](const VisibleObject& v) {
        return world.objects[static_cast<std::size_t>(v.object)].category == kHidden;
      });
  return !in_nursery(p) && !sees_the_bear;
}

struct SearchRun {
  MissionResult result;
  std::vector<MissionEvent> events;
  GroundTruthScore truth;

  bool has_phase(MissionPhase phase) const {
    return std::any_of(events.begin(), events.end(), [phase](const MissionEvent& e) {
      return e.kind == MissionEventKind::kPhase && e.phase == phase;
    });
  }
  int count(MissionEventKind kind) const {
    return static_cast<int>(std::count_if(
        events.begin(), events.end(), [kind](const MissionEvent& e) { return e.kind == kind; }));
  }
};

class MissionControllerSearchTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { house_ = new testing::SurveyedHouse(keeps_no_view_of_the_bear); }
  static void TearDownTestSuite() {
    delete house_;
    house_ = nullptr;
  }

  static MissionOptions searching() {
    MissionOptions o;
    o.next_cluster_fallback = true;
    o.search_unknown = true;
    return o;
  }

  static SearchRun run(const std::string& object, const MissionOptions& options) {
    SimulatedRobot robot(house_->world, kStart, SimulatedRobotOptions{});
    SearchRun r;
    MissionController controller({&house_->graph, &house_->world.map, &house_->encoder}, robot,
                                 object, options,
                                 [&r](const MissionEvent& e) { r.events.push_back(e); });
    controller.start();
    while (controller.tick()) robot.step();
    r.result = controller.result();
    r.truth = score_end_pose(house_->world, robot.camera(), robot.true_pose(), object);
    return r;
  }

  static testing::SurveyedHouse* house_;
};

testing::SurveyedHouse* MissionControllerSearchTest::house_ = nullptr;

TEST_F(MissionControllerSearchTest, TheGraphHasNoViewOfTheBear) {
  ASSERT_GT(house_->graph.size(), 50u);
  for (const Node& n : house_->graph.nodes()) EXPECT_FALSE(in_nursery(n.pose));
}

TEST_F(MissionControllerSearchTest, SearchesWhereTheGraphHasNoViewsAndFramesTheBear) {
  const SearchRun r = run(kHidden, searching());
  EXPECT_EQ(r.result.state, MissionState::kSucceeded) << r.result.reason;
  EXPECT_TRUE(r.truth.success);
  EXPECT_LT(r.truth.angular_error_deg, 20.0);
  EXPECT_LT(r.result.duration_s, searching().max_duration_s);
  // The events say so: the search phase, its goals, the detection, then the approach.
  EXPECT_TRUE(r.has_phase(MissionPhase::kSearch));
  EXPECT_GE(r.count(MissionEventKind::kSearchGoal), 1);
  EXPECT_GE(r.count(MissionEventKind::kDetected), 1);
  EXPECT_TRUE(r.has_phase(MissionPhase::kCenter));
  const auto search = std::find_if(r.events.begin(), r.events.end(), [](const MissionEvent& e) {
    return e.kind == MissionEventKind::kPhase && e.phase == MissionPhase::kSearch;
  });
  EXPECT_NE(search->message.find("searching for the teddy bear"), std::string::npos)
      << search->message;
  for (const MissionEvent& e : r.events) {
    if (e.kind != MissionEventKind::kSearchGoal) continue;
    ASSERT_TRUE(e.goal.has_value());
    EXPECT_GE(e.path.size(), 2u) << e.message;
  }
}

TEST_F(MissionControllerSearchTest, AnObjectThatIsNowhereEndsWithTheReasonInTime) {
  MissionOptions options = searching();
  options.max_duration_s = 240.0;
  const SearchRun r = run("spaceship", options);
  EXPECT_EQ(r.result.state, MissionState::kAborted);
  EXPECT_EQ(r.result.failure, MissionFailure::kNotFound) << r.result.reason;
  EXPECT_LE(r.result.duration_s, options.max_duration_s);
  EXPECT_TRUE(r.has_phase(MissionPhase::kSearch));
  EXPECT_NE(r.result.reason.find("nothing left to search"), std::string::npos) << r.result.reason;
  EXPECT_EQ(r.count(MissionEventKind::kDetected), 0);
}

TEST_F(MissionControllerSearchTest, WithLittleTimeLeftTheSearchEndsAtTheMissionsLimit) {
  MissionOptions options = searching();
  options.next_cluster_fallback = false;
  options.local_search = false;
  const SearchRun quick = run("spaceship", options);
  ASSERT_TRUE(quick.has_phase(MissionPhase::kSearch));
  options.max_duration_s = quick.result.duration_s - 10.0;
  const SearchRun r = run("spaceship", options);
  EXPECT_EQ(r.result.failure, MissionFailure::kTimeout) << r.result.reason;
  EXPECT_NEAR(r.result.duration_s, options.max_duration_s, 0.11);
  EXPECT_NE(r.result.reason.find("searched"), std::string::npos) << r.result.reason;
}

// Today's mission is what the search follows: switched off, the same events end with today's
// abort; switched on, the same events lead to the search.
TEST_F(MissionControllerSearchTest, SwitchedOffItAbortsAsBefore) {
  MissionOptions options = searching();
  options.search_unknown = false;
  const SearchRun off = run(kHidden, options);
  const SearchRun on = run(kHidden, searching());
  EXPECT_EQ(off.result.state, MissionState::kAborted);
  EXPECT_EQ(off.result.failure, MissionFailure::kNotFound);
  EXPECT_EQ(off.result.reason, "the teddy bear was not found at " +
                                   std::to_string(off.result.viewpoints.size()) + " viewpoint(s)");
  EXPECT_FALSE(off.has_phase(MissionPhase::kSearch));
  EXPECT_EQ(off.count(MissionEventKind::kSearchGoal), 0);
  ASSERT_LT(off.events.size(), on.events.size());
  const std::size_t last = off.events.size() - 1;
  for (std::size_t i = 0; i < last; ++i) {
    EXPECT_EQ(on.events[i].kind, off.events[i].kind) << i;
    EXPECT_EQ(on.events[i].message, off.events[i].message) << i;
    EXPECT_DOUBLE_EQ(on.events[i].stamp_s, off.events[i].stamp_s) << i;
  }
  EXPECT_EQ(on.events[last].phase, MissionPhase::kSearch);
  EXPECT_EQ(on.events[last].message.rfind(off.result.reason, 0), 0u) << on.events[last].message;
}

// A known object never reaches the search: the mission is the one without the switch.
TEST_F(MissionControllerSearchTest, AKnownObjectIsFoundAsWithoutTheSwitch) {
  MissionOptions off = searching();
  off.search_unknown = false;
  const SearchRun with = run("television", searching());
  const SearchRun without = run("television", off);
  EXPECT_EQ(with.result.state, MissionState::kSucceeded) << with.result.reason;
  EXPECT_EQ(with.result.state, without.result.state);
  EXPECT_EQ(with.result.viewpoints, without.result.viewpoints);
  EXPECT_DOUBLE_EQ(with.result.duration_s, without.result.duration_s);
  EXPECT_EQ(with.events.size(), without.events.size());
  EXPECT_FALSE(with.has_phase(MissionPhase::kSearch));
}

}  // namespace
}  // namespace vlpg
