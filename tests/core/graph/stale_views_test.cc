#include "core/graph/stale_views.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vlpg {
namespace {

PoseGraph graph() {
  PoseGraphOptions options;
  options.encoder_id = "test";
  options.dim = 4;
  return PoseGraph(options);
}

TEST(StaleViewsTest, OnlyUnlikeViewsOfTheSamePlaceAndHeadingAreStale) {
  PoseGraph g = graph();
  const std::vector<float> a{1, 0, 0, 0};
  const std::vector<float> b{0, 1, 0, 0};
  const NodeId same = g.add_node({0.0, Pose2{1.0, 1.0, 0.0}, a});
  const NodeId turned = g.add_node({0.0, Pose2{1.0, 1.0, 1.0}, a});  // Another heading.
  const NodeId far = g.add_node({0.0, Pose2{1.5, 1.0, 0.0}, a});     // 0.5 m away.
  const NodeId alike = g.add_node({0.0, Pose2{1.1, 1.0, 0.1}, b});   // Same scene as fresh.
  // Mostly 'b', a bit of 'a': cos to b ~0.95 (unchanged), cos to a ~0.30 (changed).
  const std::vector<float> fresh{0.3f, 0.95f, 0.0f, 0.0f};
  const std::vector<NodeId> stale =
      stale_views(g, {1.0, Pose2{1.05, 1.0, 0.05}, fresh}, StaleViewOptions{});
  EXPECT_EQ(stale, (std::vector<NodeId>{same}));
  (void)turned;
  (void)far;
  (void)alike;
  StaleViewOptions off;
  off.enabled = false;
  EXPECT_TRUE(stale_views(g, {1.0, Pose2{1.05, 1.0, 0.05}, fresh}, off).empty());
}

TEST(StaleViewsTest, HeadingsWrapAroundPi) {
  PoseGraph g = graph();
  const NodeId id = g.add_node({0.0, Pose2{0.0, 0.0, 3.1}, std::vector<float>{1, 0, 0, 0}});
  const std::vector<float> fresh{0, 1, 0, 0};
  EXPECT_EQ(stale_views(g, {1.0, Pose2{0.0, 0.0, -3.1}, fresh}, {}), (std::vector<NodeId>{id}));
}

TEST(StaleViewsTest, RejectsBadOptions) {
  StaleViewOptions o;
  o.same_place_radius_m = 0.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.same_place_heading_rad = 4.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.stale_similarity = 1.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
