#include "server/api/viewpoint_query_json.h"

#include <gtest/gtest.h>

#include "server/api/pose_json.h"

namespace vlpg::server {
namespace {

TEST(ViewpointQueryJsonTest, PosesAreObjectsInTheMapFrame) {
  EXPECT_EQ(pose_json({1.0, -2.5, 0.25}),
            nlohmann::json::parse(R"({"x": 1.0, "y": -2.5, "theta": 0.25})"));
}

// The REST endpoint and the CLI print the same shape; clients parse it by these names.
TEST(ViewpointQueryJsonTest, NamesEveryFieldOfTheNode) {
  const ScoredNode node{42, {1.0, 2.0, 0.5}, 0.3, 0.9};
  EXPECT_EQ(scored_node_json(node), nlohmann::json::parse(R"({"id": 42,
      "pose": {"x": 1.0, "y": 2.0, "theta": 0.5}, "similarity": 0.3, "probability": 0.9})"));
}

TEST(ViewpointQueryJsonTest, NoClusterSaysNotFoundInTheGraph) {
  ViewpointQueryResult r;
  r.top_k.push_back({7, {0.0, 0.0, 0.0}, 0.1, 0.02});
  const nlohmann::json none = viewpoint_result_json("flurbo", 20, 0.5, r);
  EXPECT_FALSE(none["found"].get<bool>());
  EXPECT_EQ(none["message"], "\"flurbo\" not found in the graph");
  EXPECT_TRUE(none["clusters"].empty());
  EXPECT_DOUBLE_EQ(none["max_probability"].get<double>(), 0.02);

  ViewpointCluster c;
  c.best = {3, {1.0, 2.0, 0.5}, 0.3, 0.9};
  c.members = {c.best};
  c.confidence = 0.8;
  r.clusters.push_back(c);
  const nlohmann::json found = viewpoint_result_json("stove", 20, 0.5, r);
  EXPECT_TRUE(found["found"].get<bool>());
  EXPECT_TRUE(found["message"].is_null());
  EXPECT_EQ(found["clusters"][0]["rank"], 1);
  EXPECT_EQ(found["clusters"][0]["best_node"]["id"], 3);
}

}  // namespace
}  // namespace vlpg::server
