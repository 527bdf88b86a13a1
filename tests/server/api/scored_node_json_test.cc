#include "server/api/scored_node_json.h"

#include <gtest/gtest.h>

#include "server/api/pose_json.h"

namespace vlpg::server {
namespace {

TEST(ScoredNodeJsonTest, PosesAreObjectsInTheMapFrame) {
  EXPECT_EQ(pose_json({1.0, -2.5, 0.25}),
            nlohmann::json::parse(R"({"x": 1.0, "y": -2.5, "theta": 0.25})"));
}

// The REST endpoint and the CLI print the same shape; clients parse it by these names.
TEST(ScoredNodeJsonTest, NamesEveryFieldOfTheNode) {
  const ScoredNode node{42, {1.0, 2.0, 0.5}, 0.3, 0.9};
  EXPECT_EQ(scored_node_json(node), nlohmann::json::parse(R"({"id": 42,
      "pose": {"x": 1.0, "y": 2.0, "theta": 0.5}, "similarity": 0.3, "probability": 0.9})"));
}

}  // namespace
}  // namespace vlpg::server
