#include "core/graph/viewpoint_query.h"

#include <gtest/gtest.h>

#include <random>

#include "core/graph/graph_error.h"

namespace vlpg {
namespace {

constexpr int kDim = 32;

std::vector<float> direction(int axis, double noise, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, noise);
  std::vector<float> v(kDim);
  for (float& x : v) x = static_cast<float>(n(rng));
  v[static_cast<std::size_t>(axis)] += 1.0f;
  return v;
}

class ViewpointQueryTest : public ::testing::Test {
 protected:
  ViewpointQueryTest()
      : map_(OccupancyGrid::filled(300, 300, 0.05, {-7.5, -7.5, 0.0}, OccupancyGrid::kFree)),
        graph_([] {
          PoseGraphOptions o;
          o.dim = kDim;
          o.encoder_id = "test";
          return o;
        }()) {
    std::mt19937 rng(3);
    // Instance A: 8 views near (2, 0) looking at +x; instance B: 4 views near (-3, 3)
    // looking at +y; everything else sees axis 2 (background).
    for (int i = 0; i < 8; ++i) {
      graph_.add_node(
          {0, {2.0 + 0.05 * i, 0.1 * (i % 3), 0.05 * (i % 2)}, direction(0, 0.05, rng)});
    }
    for (int i = 0; i < 4; ++i) {
      graph_.add_node({0, {-3.0 + 0.1 * i, 3.0, kPi / 2}, direction(0, 0.08, rng)});
    }
    for (int i = 0; i < 40; ++i) {
      graph_.add_node({0, {-6.0 + 0.3 * i, -5.0, 0.0}, direction(2, 0.05, rng)});
    }
    object_ = direction(0, 0.0, rng);
    other_ = direction(2, 0.0, rng);
  }

  ViewpointQueryOptions options() const {
    ViewpointQueryOptions o;
    o.top_k = 14;
    o.dbscan = {0.5, 3};
    return o;
  }

  OccupancyGrid map_;
  PoseGraph graph_;
  std::vector<float> object_;
  std::vector<float> other_;
};

TEST_F(ViewpointQueryTest, RanksClustersBySizeWithBestViewpointsFromTheirMembers) {
  ViewpointQuery query(map_, options());
  const ViewpointQueryResult r = query.run(graph_, {"test", object_, other_});
  ASSERT_EQ(r.top_k.size(), 14u);
  for (std::size_t i = 1; i < r.top_k.size(); ++i) {
    EXPECT_GE(r.top_k[i - 1].probability, r.top_k[i].probability);
  }
  ASSERT_EQ(r.clusters.size(), 2u);
  EXPECT_EQ(r.clusters[0].members.size(), 8u);
  EXPECT_EQ(r.clusters[1].members.size(), 4u);
  EXPECT_NEAR(r.clusters[0].best.pose.x, 2.2, 0.3);
  EXPECT_NEAR(r.clusters[1].best.pose.y, 3.0, 1e-9);
  double confidence = 0.0;
  for (const ViewpointCluster& c : r.clusters) {
    confidence += c.confidence;
    EXPECT_GT(c.overlap_m2, 0.0);
    const bool best_is_member = std::any_of(c.members.begin(), c.members.end(),
                                            [&](const ScoredNode& m) { return m.id == c.best.id; });
    EXPECT_TRUE(best_is_member);
  }
  EXPECT_GT(r.clusters[0].confidence, r.clusters[1].confidence);
  EXPECT_LE(confidence, 1.0 + 1e-9);
  // Object views score near 1 under the two-prompt softmax with logit scale 100.
  EXPECT_GT(r.clusters[0].best.probability, 0.99);
}

TEST_F(ViewpointQueryTest, ProbabilityIsTheTwoPromptSoftmax) {
  ViewpointQuery query(map_, options());
  const ViewpointQueryResult r = query.run(graph_, {"test", object_, other_});
  for (const ScoredNode& n : r.top_k) {
    const std::size_t row = *graph_.row_of(n.id);
    std::vector<float> e(kDim);
    graph_.embeddings().decode_row(row, e);
    double s1 = 0.0, s2 = 0.0, n1 = 0.0, n2 = 0.0;
    for (int j = 0; j < kDim; ++j) {
      s1 += e[j] * object_[j];
      s2 += e[j] * other_[j];
      n1 += object_[j] * object_[j];
      n2 += other_[j] * other_[j];
    }
    s1 /= std::sqrt(n1);
    s2 /= std::sqrt(n2);
    const double p = std::exp(100 * s1) / (std::exp(100 * s1) + std::exp(100 * s2));
    EXPECT_NEAR(n.probability, p, 1e-6);
    EXPECT_NEAR(n.similarity, s1, 1e-6);
  }
}

TEST_F(ViewpointQueryTest, MinProbabilityLeavesOutClustersAndNoiseOfUnlikelyMatches) {
  ViewpointQueryOptions o = options();
  o.min_probability = 0.9;
  ViewpointQuery query(map_, o);
  // The object's views score near 1: both clusters stay.
  EXPECT_EQ(query.run(graph_, {"test", object_, other_}).clusters.size(), 2u);
  // A word no view shows, against an "else" prompt every view resembles: the top k are only
  // the least bad matches, each with p(object) near 0.
  std::mt19937 rng(5);
  const std::vector<float> unseen = direction(5, 0.0, rng);
  std::vector<float> everything(kDim, 0.0f);
  everything[0] = everything[2] = 1.0f;
  const ViewpointQueryResult r = query.run(graph_, {"test", unseen, everything});
  EXPECT_EQ(r.top_k.size(), 14u) << "top_k is kept whole";
  EXPECT_TRUE(r.clusters.empty());
  EXPECT_TRUE(r.noise.empty());
  o.min_probability = 0.0;
  ViewpointQuery all(map_, o);
  const ViewpointQueryResult kept = all.run(graph_, {"test", unseen, everything});
  EXPECT_FALSE(kept.clusters.empty() && kept.noise.empty());
  for (const ViewpointCluster& c : kept.clusters) EXPECT_LT(c.members.front().probability, 0.1);
}

TEST_F(ViewpointQueryTest, RefusesAQueryFromAnotherEmbeddingSpace) {
  ViewpointQuery query(map_, options());
  try {
    query.run(graph_, {"clip-vit-b32", object_, other_});
    FAIL() << "no error";
  } catch (const GraphError& e) {
    EXPECT_EQ(e.code(), GraphErrorCode::kEncoderMismatch);
  }
  const std::vector<float> short_prompt(kDim - 1, 1.0f);
  EXPECT_THROW(query.run(graph_, {"test", short_prompt, other_}), GraphError);
}

TEST_F(ViewpointQueryTest, EmptyGraphGivesNoClusters) {
  PoseGraphOptions o;
  o.dim = kDim;
  o.encoder_id = "test";
  const PoseGraph empty(o);
  ViewpointQuery query(map_, options());
  const ViewpointQueryResult r = query.run(empty, {"test", object_, other_});
  EXPECT_TRUE(r.top_k.empty());
  EXPECT_TRUE(r.clusters.empty());
}

TEST(ViewpointQueryOptionsTest, RejectsBadValues) {
  ViewpointQueryOptions o;
  o.top_k = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.logit_scale = -1;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = {};
  o.dbscan.eps = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  for (const double p : {-0.1, 1.5, std::nan("")}) {
    o = {};
    o.min_probability = p;
    EXPECT_THROW(o.validate(), std::invalid_argument) << p;
  }
}

}  // namespace
}  // namespace vlpg
