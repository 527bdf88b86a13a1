// Closed-loop evaluation episodes in the shipped house (paper Sec. V): every method runs the same
// perturbed scenario, the record is consistent with eq. 8, and the local search replans when
// an occluder hides the object from the initial viewpoint.

#include "core/eval/episode_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "core/eval/sae.h"
#include "core/graph/viewpoint_query.h"
#include "core/nav/mission_options.h"
#include "core/perception/query_prompt.h"
#include "tests/core/surveyed_house.h"

namespace vlpg {
namespace {

constexpr Pose2 kStart = testing::SurveyedHouse::kStart;

struct House : testing::SurveyedHouse {
  EpisodeRunner runner{world, "two_bedroom_house", graph, encoder, kStart, {}};
};

class EpisodeRunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { house_ = new House(); }
  static void TearDownTestSuite() {
    delete house_;
    house_ = nullptr;
  }
  static House* house_;
};

House* EpisodeRunnerTest::house_ = nullptr;

void expect_consistent(const EpisodeRecord& e) {
  EXPECT_EQ(e.outcome == "succeeded", e.success) << e.outcome;
  EXPECT_DOUBLE_EQ(e.sae_term, sae_term(e.success, e.angular_error_deg));
  EXPECT_LE(e.sim_time_s, 300.0 + 0.2) << "an episode ends after 5 simulated minutes";
  ASSERT_FALSE(e.trajectory.empty());
  EXPECT_EQ(e.trajectory.back(), e.final_pose);
  EXPECT_FALSE(e.objects.empty());
  EXPECT_GE(e.path_length_m, 0.0);
}

TEST_F(EpisodeRunnerTest, VlpgNavFindsAndCentresTheTelevision) {
  const EpisodeRecord e =
      house_->runner.run({EvalMethod::kVlpgNav, "television", Perturbation::kNominal, 7});
  expect_consistent(e);
  EXPECT_TRUE(e.success) << e.outcome;
  EXPECT_LT(e.angular_error_deg, 15.0);
  ASSERT_TRUE(e.pixel_error_px.has_value());
  EXPECT_LT(*e.pixel_error_px, 40.0);
  EXPECT_EQ(e.world, "two_bedroom_house");
  EXPECT_EQ(e.method, "vlpg_nav");
}

TEST_F(EpisodeRunnerTest, EveryMethodMeetsTheSameScenario) {
  std::vector<EpisodeRecord> records;
  for (EvalMethod m : {EvalMethod::kVlpg, EvalMethod::kVlpgCentering, EvalMethod::kVlpgNav}) {
    records.push_back(house_->runner.run({m, "oven", Perturbation::kRandomStart, 3}));
    expect_consistent(records.back());
  }
  for (const EpisodeRecord& e : records) {
    EXPECT_EQ(e.start, records.front().start) << e.method;
    EXPECT_NE(e.start, kStart) << "random_start moves the start";
  }
}

// The initial viewpoint the runner computes for 'object' (its first cluster's best view).
Pose2 initial_viewpoint(const House& house, const std::string& object) {
  ViewpointQuery query(house.world.map, MissionOptions{}.query);
  const std::vector<float> prompt = house.encoder.encode_text(object_prompt(object));
  const std::vector<float> other = house.encoder.encode_text(other_prompt());
  const ViewpointQueryResult r = query.run(house.graph, {house.encoder.id(), prompt, other});
  EXPECT_FALSE(r.clusters.empty()) << object;
  return r.clusters.empty() ? kStart : r.clusters.front().best.pose;
}

// The robot starts on the initial viewpoint, so no view on the way there can find the object
// around the occluder: from the viewpoint it is hidden, and only the local search (eq. 6-7)
// can move the robot to where it shows.
TEST_F(EpisodeRunnerTest, AnOccluderMakesTheLocalSearchReplan) {
  int replanned = 0;
  int vlpg_nav_successes = 0;
  int centering_only_successes = 0;
  const std::vector<std::string> objects = {"oven", "television", "beanbag"};
  for (const std::string& object : objects) {
    const EpisodeRunner runner(house_->world, "two_bedroom_house", house_->graph, house_->encoder,
                               initial_viewpoint(*house_, object), {});
    const EpisodeRecord nav =
        runner.run({EvalMethod::kVlpgNav, object, Perturbation::kOccluded, 5});
    const EpisodeRecord centering =
        runner.run({EvalMethod::kVlpgCentering, object, Perturbation::kOccluded, 5});
    expect_consistent(nav);
    expect_consistent(centering);
    EXPECT_EQ(centering.replans, 0) << "baseline 3 has no local search";
    std::cout << object << ": VLPG-Nav " << nav.outcome << ", " << nav.replans
              << " replans; VLPG + centering " << centering.outcome << "\n";
    replanned += nav.replans > 0 ? 1 : 0;
    vlpg_nav_successes += nav.success ? 1 : 0;
    centering_only_successes += centering.success ? 1 : 0;
    if (nav.replans > 0) {
      EXPECT_TRUE(nav.probability_map.has_value()) << object;
      EXPECT_EQ(nav.viewpoints.size(), static_cast<std::size_t>(nav.replans) + 1) << object;
    }
  }
  EXPECT_GE(replanned, 2) << "of " << objects.size() << " objects hidden from their viewpoint";
  EXPECT_GT(vlpg_nav_successes, centering_only_successes);
}

TEST_F(EpisodeRunnerTest, FrontierBaselineExploresWithoutTheGraph) {
  const EpisodeRecord e =
      house_->runner.run({EvalMethod::kFrontier, "television", Perturbation::kNominal, 2});
  expect_consistent(e);
  EXPECT_EQ(e.clusters_tried, 0) << "baseline 1 never queries the VLPG";
  EXPECT_GT(e.path_length_m, 0.5);
}

TEST_F(EpisodeRunnerTest, AnUnknownObjectIsAScenarioError) {
  EXPECT_THROW(house_->runner.run({EvalMethod::kVlpgNav, "spaceship", Perturbation::kNominal, 1}),
               ScenarioError);
}

}  // namespace
}  // namespace vlpg
