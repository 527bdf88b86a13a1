#include "core/graph/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/graph/graph_error.h"

namespace vlpg {
namespace {

constexpr int kDim = 16;

PoseGraphOptions small_options() {
  PoseGraphOptions o;
  o.dim = kDim;
  o.encoder_id = "test";
  o.novelty_eps = 0.9;
  o.novelty_radius_m = 1.0;
  return o;
}

std::vector<float> basis(int i, float noise = 0.0f, unsigned seed = 1) {
  std::vector<float> v(kDim, 0.0f);
  v[static_cast<std::size_t>(i)] = 1.0f;
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, noise);
  if (noise > 0.0f) {
    for (float& x : v) x += n(rng);
  }
  return v;
}

GraphErrorCode error_code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const GraphError& e) {
    return e.code();
  }
  ADD_FAILURE() << "no GraphError thrown";
  return GraphErrorCode::kUnknownNode;
}

TEST(PoseGraphTest, NoveltyFollowsEq2NearbyAndNewPlacesAlwaysEnter) {
  PoseGraph graph(small_options());
  const auto a = basis(0);
  EXPECT_EQ(graph.insert_if_novel({0.0, {0, 0, 0}, a}).decision, InsertDecision::kInsertedNewPlace);
  // Same view 0.3 m away: similarity 1 >= eps, redundant; it reports the similar node.
  const InsertResult same = graph.insert_if_novel({0.1, {0.3, 0, 0}, a});
  EXPECT_EQ(same.decision, InsertDecision::kRejectedRedundant);
  EXPECT_EQ(same.id, graph.nodes()[0].id);
  EXPECT_NEAR(same.max_similarity, 1.0, 1e-6);
  // A different view at the same place: novel.
  EXPECT_EQ(graph.insert_if_novel({0.2, {0.3, 0, 0}, basis(1)}).decision,
            InsertDecision::kInsertedNovelView);
  // The same view as the first, but 5 m away: a new place.
  EXPECT_EQ(graph.insert_if_novel({0.3, {5, 0, 0}, a}).decision, InsertDecision::kInsertedNewPlace);
  EXPECT_EQ(graph.size(), 3u);
}

TEST(PoseGraphTest, EpsIsAStrictThreshold) {
  PoseGraphOptions o = small_options();
  std::vector<float> b(kDim, 0.0f);
  b[0] = 0.6f;
  b[1] = 0.8f;  // cos(basis 0, b) = 0.6 exactly.
  o.novelty_eps = 0.6;
  PoseGraph strict(o);
  strict.add_node({0, {0, 0, 0}, basis(0)});
  EXPECT_FALSE(strict.insert_if_novel({0, {0, 0, 0}, b}).inserted());
  o.novelty_eps = 0.61;
  PoseGraph loose(o);
  loose.add_node({0, {0, 0, 0}, basis(0)});
  EXPECT_TRUE(loose.insert_if_novel({0, {0, 0, 0}, b}).inserted());
}

TEST(PoseGraphTest, GlobalScopeComparesAgainstEveryNode) {
  PoseGraphOptions o = small_options();
  o.novelty_global = true;
  PoseGraph graph(o);
  graph.add_node({0, {0, 0, 0}, basis(0)});
  graph.add_node({0, {0.5, 0, 0}, basis(1)});
  graph.add_node({0, {9, 9, 0}, basis(2)});
  // Near node 1 (different view) but identical to the far node 3: redundant globally.
  const InsertResult r = graph.test_novelty({0, {0.4, 0, 0}, basis(2)});
  EXPECT_EQ(r.decision, InsertDecision::kRejectedRedundant);
  EXPECT_EQ(r.id, 3);
}

TEST(PoseGraphTest, BulkPoseUpdateKeepsEmbeddingsAttached) {
  PoseGraph graph(small_options());
  for (int i = 0; i < 5; ++i) graph.add_node({double(i), {double(i), 0, 0}, basis(i)});
  const std::vector<std::pair<NodeId, Pose2>> moved = {{2, {7, 7, 1}}, {4, {-3, 2, -1}}};
  graph.update_poses(moved);
  std::vector<float> row(kDim);
  for (const auto& [id, pose] : moved) {
    const std::size_t r = *graph.row_of(id);
    EXPECT_EQ(graph.nodes()[r].pose, pose);
    graph.embeddings().decode_row(r, row);
    EXPECT_FLOAT_EQ(row[static_cast<std::size_t>(id - 1)], 1.0f) << "node " << id;
  }
  // The spatial index follows: the same view at the new place is redundant.
  EXPECT_FALSE(graph.test_novelty({0, {7, 7.2, 0}, basis(1)}).inserted());
}

TEST(PoseGraphTest, BulkPoseUpdateIsAllOrNothing) {
  PoseGraph graph(small_options());
  graph.add_node({0, {1, 1, 0}, basis(0)});
  const std::vector<std::pair<NodeId, Pose2>> bad = {{1, {5, 5, 0}}, {99, {0, 0, 0}}};
  EXPECT_EQ(error_code_of([&] { graph.update_poses(bad); }), GraphErrorCode::kUnknownNode);
  EXPECT_EQ(graph.nodes()[0].pose, (Pose2{1, 1, 0}));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<NodeId, Pose2>> non_finite = {{1, {nan, 0, 0}}};
  EXPECT_EQ(error_code_of([&] { graph.update_poses(non_finite); }), GraphErrorCode::kNonFinitePose);
}

TEST(PoseGraphTest, RemoveNodeKeepsRowsPairedAndDropsEdges) {
  PoseGraph graph(small_options());
  for (int i = 0; i < 4; ++i) graph.add_node({0, {double(i), 0, 0}, basis(i)});
  graph.add_edge({1, 2, {1, 0, 0}});
  graph.add_edge({2, 3, {1, 0, 0}});
  graph.add_edge({3, 4, {1, 0, 0}});
  EXPECT_TRUE(graph.remove_node(2));
  EXPECT_FALSE(graph.remove_node(2));
  EXPECT_EQ(graph.size(), 3u);
  EXPECT_EQ(graph.edges().size(), 1u);
  std::vector<float> row(kDim);
  for (std::size_t r = 0; r < graph.size(); ++r) {
    graph.embeddings().decode_row(r, row);
    const NodeId id = graph.nodes()[r].id;
    EXPECT_EQ(*graph.row_of(id), r);
    EXPECT_FLOAT_EQ(row[static_cast<std::size_t>(id - 1)], 1.0f) << "node " << id;
  }
  EXPECT_EQ(graph.add_node({0, {0, 0, 0}, basis(5)}), 5);  // Ids are never reused.
}

TEST(PoseGraphTest, BadInputIsRejectedWithTypedErrorsAndChangesNothing) {
  PoseGraph graph(small_options());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<float> short_embedding(kDim - 1, 1.0f);
  std::vector<float> nan_embedding = basis(0);
  nan_embedding[3] = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> zero(kDim, 0.0f);
  EXPECT_EQ(error_code_of([&] {
              graph.add_node({0, {0, 0, 0}, short_embedding});
            }),
            GraphErrorCode::kWrongDim);
  EXPECT_EQ(error_code_of([&] {
              graph.insert_if_novel({0, {nan, 0, 0}, basis(0)});
            }),
            GraphErrorCode::kNonFinitePose);
  EXPECT_EQ(error_code_of([&] {
              graph.add_node({0, {0, 0, 0}, nan_embedding});
            }),
            GraphErrorCode::kNonFiniteEmbedding);
  EXPECT_EQ(error_code_of([&] {
              graph.add_node({0, {0, 0, 0}, zero});
            }),
            GraphErrorCode::kZeroEmbedding);
  EXPECT_EQ(graph.size(), 0u);
  graph.add_node({0, {0, 0, 0}, basis(0)}, 7);
  EXPECT_EQ(error_code_of([&] {
              graph.add_node({0, {0, 0, 0}, basis(1)}, 7);
            }),
            GraphErrorCode::kDuplicateNode);
  EXPECT_EQ(error_code_of([&] { graph.add_edge({7, 8, {}}); }), GraphErrorCode::kUnknownNode);
  EXPECT_EQ(graph.size(), 1u);
  EXPECT_TRUE(graph.edges().empty());
}

TEST(PoseGraphTest, OptionsAreValidated) {
  PoseGraphOptions o = small_options();
  o.novelty_eps = 1.5;
  EXPECT_THROW(PoseGraph{o}, std::invalid_argument);
  o = small_options();
  o.dim = 0;
  EXPECT_THROW(PoseGraph{o}, std::invalid_argument);
  o = small_options();
  o.encoder_id.clear();
  EXPECT_THROW(PoseGraph{o}, std::invalid_argument);
}

// The default once named "sim-concept-v1", an id no encoder makes (SimEncoder's are
// "sim-concept-v2/..."): a graph must be told whose embeddings it holds.
TEST(PoseGraphTest, DefaultOptionsNameNoEncoder) {
  EXPECT_EQ(PoseGraphOptions{}.encoder_id, "");
  try {
    PoseGraph graph{PoseGraphOptions{}};
    FAIL() << "a graph without an encoder id was built";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("encoder_id"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vlpg
