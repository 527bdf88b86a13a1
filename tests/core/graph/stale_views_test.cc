#include "core/graph/stale_views.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "core/perception/query_prompt.h"
#include "core/sim/perturbation.h"
#include "tests/core/surveyed_house.h"

namespace vlpg {
namespace {

// A 4-d space: axis 0 is the object's prompt, axis 1 the other prompt's.
const std::vector<float> kObjectPrompt{1, 0, 0, 0};
const std::vector<float> kOtherPrompt{0, 1, 0, 0};
const std::vector<float> kShowsObject{0.9f, 0.1f, 0.4f, 0.0f};  // p(object) ~1.
const std::vector<float> kNoObject{0.0f, 0.3f, 0.95f, 0.0f};    // p(object) ~0.
const std::vector<float> kUnsure{0.3f, 0.3f, 0.9f, 0.0f};       // p(object) 0.5.

PoseGraph graph() {
  PoseGraphOptions options;
  options.encoder_id = "test";
  options.dim = 4;
  return PoseGraph(options);
}

// A 4 m x 4 m room walled all round, a 0.4 m box (the object) at (3.0, 2.0).
const OccupancyGrid& room() {
  static const OccupancyGrid grid = [] {
    OccupancyGrid g = OccupancyGrid::filled(80, 80, 0.05, Pose2{}, OccupancyGrid::kFree);
    for (int i = 0; i < 80; ++i) {
      for (const CellIndex c :
           {CellIndex{i, 0}, CellIndex{i, 79}, CellIndex{0, i}, CellIndex{79, i}}) {
        g.set_value(c, OccupancyGrid::kOccupied);
      }
    }
    for (int x = 56; x < 64; ++x) {
      for (int y = 36; y < 44; ++y) g.set_value({x, y}, OccupancyGrid::kOccupied);
    }
    return g;
  }();
  return grid;
}

MissionView mission(bool detected = false) {
  return {{"test", kObjectPrompt, kOtherPrompt}, 100.0, detected};
}

StaleViews rule(const StaleViewOptions& options = {}) {
  return StaleViews(room(), FovOptions{}, options);
}

// Views without the object from 'at', turned 0.3 rad to either side: what they retired.
std::vector<NodeId> look_around(StaleViews& stale, const PoseGraph& g, const Pose2& at) {
  std::vector<NodeId> retired;
  for (const double turn : {-0.3, 0.3}) {
    const Pose2 p{at.x, at.y, at.theta + turn};
    for (const NodeId id : stale.review(g, {1.0, p, kNoObject}, mission())) retired.push_back(id);
  }
  return retired;
}

TEST(StaleViewsTest, ANodeIsStaleOnceTheMissionSawItsSightWithoutTheObject) {
  PoseGraph g = graph();
  const NodeId showed = g.add_node({0.0, Pose2{0.8, 2.0, 0.0}, kShowsObject});
  const NodeId aside = g.add_node({0.0, Pose2{0.8, 2.0, 1.6}, kShowsObject});  // Looks aside.
  const NodeId never = g.add_node({0.0, Pose2{0.8, 2.1, 0.0}, kNoObject});     // Never showed.
  StaleViews stale = rule();
  // Turned 0.3 rad to the right the view misses the left of the node's sight (the object may be
  // there); turned left as well, the mission has seen all of it without the object.
  EXPECT_TRUE(stale.review(g, {1.0, Pose2{0.85, 2.0, -0.3}, kNoObject}, mission()).empty());
  EXPECT_EQ(stale.review(g, {2.0, Pose2{0.85, 2.0, 0.3}, kNoObject}, mission()),
            (std::vector<NodeId>{showed}));
  (void)aside;
  (void)never;
}

TEST(StaleViewsTest, NothingIsStaleWhileTheViewsMayShowTheObject) {
  PoseGraph g = graph();
  g.add_node({0.0, Pose2{0.8, 2.0, 0.0}, kShowsObject});
  const Pose2 same{0.8, 2.0, 0.0};
  StaleViews stale = rule();
  EXPECT_TRUE(stale.review(g, {1.0, same, kShowsObject}, mission()).empty()) << "unchanged";
  EXPECT_TRUE(stale.review(g, {1.0, same, kUnsure}, mission()).empty()) << "p 0.5 > 0.1";
  EXPECT_TRUE(stale.review(g, {1.0, same, kNoObject}, mission(true)).empty()) << "detected";
  StaleViewOptions off;
  off.enabled = false;
  StaleViews disabled = rule(off);
  EXPECT_TRUE(disabled.review(g, {1.0, same, kNoObject}, mission()).empty());
  // None of those views counted as seen without the object: the first that does retires.
  StaleViewOptions strict;
  strict.shown_probability = 0.9;
  PoseGraph unsure = graph();
  unsure.add_node({0.0, same, kUnsure});  // p(object) 0.5: below 0.9, never stale.
  StaleViews strict_rule = rule(strict);
  EXPECT_TRUE(look_around(strict_rule, unsure, same).empty());
  // Nothing so far counted as seen without the object: a view turned one way is not enough.
  EXPECT_TRUE(stale.review(g, {1.0, Pose2{0.8, 2.0, -0.3}, kNoObject}, mission()).empty());
  EXPECT_EQ(stale.review(g, {1.0, Pose2{0.8, 2.0, 0.3}, kNoObject}, mission()).size(), 1u);
}

TEST(StaleViewsTest, AWallBetweenTheCamerasLeavesTheNodesSightUnseen) {
  OccupancyGrid walled = room();
  for (int y = 0; y < walled.height(); ++y) walled.set_value({35, y}, OccupancyGrid::kOccupied);
  PoseGraph g = graph();
  g.add_node({0.0, Pose2{1.85, 2.0, 0.0}, kShowsObject});  // Beyond the wall at x = 1.75 m.
  StaleViews stale(walled, FovOptions{}, {});
  EXPECT_TRUE(look_around(stale, g, Pose2{1.7, 2.0, 0.0}).empty());
  StaleViews open = rule();  // Without the wall the same views retire it.
  EXPECT_EQ(look_around(open, g, Pose2{1.7, 2.0, 0.0}).size(), 1u);
}

TEST(StaleViewsTest, ReviewKeepsAViewThatRetiresEvenWhenEq2CallsItRedundant) {
  PoseGraph g = graph();
  const NodeId showed = g.add_node({0.0, Pose2{0.8, 2.0, 0.0}, kShowsObject});
  const NodeId place = g.add_node({0.0, Pose2{0.8, 2.0, 0.31}, kNoObject});  // Eq. 2's twin.
  const NodeInput fresh{1.0, Pose2{0.8, 2.0, 0.3}, kNoObject};
  StaleViews stale = rule();
  const MissionView m = mission();
  EXPECT_TRUE(stale.review(g, {1.0, Pose2{0.8, 2.0, -0.3}, kNoObject}, m).empty());
  const ViewReview explored = review_view(g, fresh, nullptr, nullptr);
  EXPECT_TRUE(explored.retired.empty()) << "without a mission views are only added";
  EXPECT_FALSE(explored.insert.inserted());
  EXPECT_EQ(explored.insert.id, place);
  const ViewReview seen = review_view(g, fresh, &stale, &m);
  EXPECT_EQ(seen.retired, (std::vector<NodeId>{showed}));
  EXPECT_TRUE(seen.insert.inserted());
}

TEST(StaleViewsTest, RejectsBadOptions) {
  StaleViewOptions o;
  o.shown_probability = 0.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.absent_probability = 0.5;  // Not below shown_probability.
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.min_coverage = 1.5;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.min_coverage = 0.0;
  try {
    StaleViews(room(), FovOptions{}, o);
    FAIL() << "the rule took a bad option";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_coverage"), std::string::npos) << e.what();
  }
}

// The simulated encoder's views of the shipped house (a lattice survey): the graph's views that
// show the coffee table, revisited 0.1 m and 5 degrees off with fresh encoder noise.
class StaleViewsInTheHouseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { house_ = new testing::SurveyedHouse(); }
  static void TearDownTestSuite() { delete house_; }

  // Every view of the graph that shows 'object', revisited in 'world': the nodes retired.
  static std::vector<NodeId> revisit(const World& world, const std::string& object,
                                     std::vector<NodeId>& showing, double look_rad = 0.4) {
    const std::vector<float> o = house_->encoder.encode_text(object_prompt(object));
    const std::vector<float> other = house_->encoder.encode_text(other_prompt());
    const MissionView m{{house_->encoder.id(), o, other}, 100.0, false};
    const ColumnCamera camera(world, CameraOptions{});
    std::vector<NodeId> retired;
    std::uint64_t seed = 100000;
    for (const Node& n : house_->graph.nodes()) {
      if (object_probability(house_->graph, n.id, m.text, 100.0) < 0.5) continue;
      showing.push_back(n.id);
      StaleViews stale(world.map, FovOptions{}, {});  // One mission per revisit.
      // The robot 0.1 m off the node, looking around: 5 degrees off its heading, then
      // 'look_rad' to either side.
      const Pose2 at{n.pose.x + 0.1 * std::cos(n.pose.theta + 1.0),
                     n.pose.y + 0.1 * std::sin(n.pose.theta + 1.0),
                     n.pose.theta + 5.0 * std::numbers::pi / 180.0};
      for (const double turn : {0.0, -look_rad, look_rad}) {
        const Pose2 p{at.x, at.y, at.theta + turn};
        const std::vector<float> e =
            house_->encoder.encode_view(camera.render_view(p), world, ++seed);
        for (const NodeId id : stale.review(house_->graph, {1.0, p, e}, m)) {
          retired.push_back(id);
        }
      }
    }
    std::sort(retired.begin(), retired.end());  // Each node once.
    retired.erase(std::unique(retired.begin(), retired.end()), retired.end());
    return retired;
  }

  static testing::SurveyedHouse* house_;
};

testing::SurveyedHouse* StaleViewsInTheHouseTest::house_ = nullptr;

// A stress test of the rule (the table in docs/robot_link.md): every view of the graph showing
// the object is revisited by a mission that stands 0.1 m off it and looks around. In the
// unchanged house a few views still lose their p(object) to such a shift (the simulated
// encoder's p follows a few percent of image share); almost none may be retired.
TEST_F(StaleViewsInTheHouseTest, RevisitsOfAnUnchangedHouseRetireAlmostNothing) {
  for (const char* object : {"coffee table", "television", "oven", "bed"}) {
    std::vector<NodeId> showing;
    const std::vector<NodeId> retired = revisit(house_->world, object, showing);
    std::cout << object << ": " << retired.size() << " retirements by revisits of "
              << showing.size() << " views that showed it\n";
    EXPECT_GT(showing.size(), 10u) << object;
    EXPECT_LE(retired.size(), showing.size() / 50) << object;
  }
}

TEST_F(StaleViewsInTheHouseTest, RevisitsAfterTheObjectMovedRetireTheViewsThatShowedIt) {
  const World& w = house_->world;
  std::size_t table = w.objects.size();
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    if (w.objects[i].name == "coffee_table_1") table = i;
  }
  ASSERT_LT(table, w.objects.size());
  const World moved = displace_object(w, table, {0.0, 1.5});
  std::vector<NodeId> showing;
  const std::vector<NodeId> retired = revisit(moved, "coffee table", showing);
  std::cout << retired.size() << " retirements by revisits of " << showing.size()
            << " views that showed the coffee table\n";
  EXPECT_GE(retired.size(), showing.size() / 4);  // Some still see it where it now stands.
  for (const NodeId id : retired) {
    EXPECT_TRUE(std::find(showing.begin(), showing.end(), id) != showing.end()) << id;
  }
}

}  // namespace
}  // namespace vlpg
