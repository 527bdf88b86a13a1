#include "core/eval/eval_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace vlpg {
namespace {

EpisodeRecord episode(const std::string& method, const std::string& object, std::uint64_t seed,
                      bool success, double angular_error_deg, double path_length_m) {
  EpisodeRecord r;
  r.method = method;
  r.object = object;
  r.perturbation = "nominal";
  r.seed = seed;
  r.success = success;
  r.angular_error_deg = angular_error_deg;
  r.path_length_m = path_length_m;
  return r;
}

TEST(EvalStatisticsTest, AggregatesPerSeedBeforeTheInterval) {
  // Seed 1 has two episodes (path 0 and 2: mean 1), seeds 2 and 3 one each (2 and 3): the
  // per-seed means are 1, 2, 3, so mean 2 and half-width 2.4841, not the flat mean 1.75.
  const std::vector<EpisodeRecord> records = {episode("vlpg_nav", "oven", 1, true, 0.0, 0.0),
                                              episode("vlpg_nav", "oven", 1, true, 0.0, 2.0),
                                              episode("vlpg_nav", "oven", 2, false, 0.0, 2.0),
                                              episode("vlpg_nav", "oven", 3, true, 45.0, 3.0)};
  const EvalSummary s = summarize(records, "vlpg_nav");
  EXPECT_EQ(s.episodes, 4);
  EXPECT_EQ(s.seeds, 3);
  EXPECT_DOUBLE_EQ(s.path_length_m.mean, 2.0);
  EXPECT_NEAR(*s.path_length_m.half_width, 2.4841, 1e-4);
  // Success per seed 1, 0, 1; SAE per seed 1, 0, exp(-0.25).
  EXPECT_DOUBLE_EQ(s.success_rate.mean, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.sae.mean, (1.0 + 0.0 + std::exp(-0.25)) / 3.0);
  // The angular error is over the successes only: (0 + 0 + 45) / 3.
  ASSERT_TRUE(s.angular_error_deg.has_value());
  EXPECT_DOUBLE_EQ(*s.angular_error_deg, 15.0);
  EXPECT_FALSE(s.pixel_error_px.has_value());
  EXPECT_THROW(summarize({}), std::invalid_argument);
}

TEST(EvalStatisticsTest, MeansOfReplansTimeAndPixelError) {
  std::vector<EpisodeRecord> records = {episode("vlpg", "tv", 1, true, 10.0, 1.0),
                                        episode("vlpg", "tv", 1, false, 180.0, 1.0)};
  records[0].replans = 2;
  records[0].sim_time_s = 10.0;
  records[0].pixel_error_px = 12.0;
  records[1].replans = 5;
  records[1].sim_time_s = 30.0;
  records[1].clusters_tried = 2;
  const EvalSummary s = summarize(records);
  EXPECT_DOUBLE_EQ(s.replans.mean, 3.5);
  EXPECT_DOUBLE_EQ(s.sim_time_s.mean, 20.0);
  EXPECT_DOUBLE_EQ(s.clusters_tried.mean, 1.0);
  EXPECT_FALSE(s.sae.half_width.has_value());  // One seed: no interval.
  EXPECT_DOUBLE_EQ(*s.pixel_error_px, 12.0);
  EXPECT_DOUBLE_EQ(*s.angular_error_deg, 10.0);
}

TEST(EvalStatisticsTest, GroupsInPaperMethodOrder) {
  std::vector<EpisodeRecord> records = {
      episode("zzz", "oven", 1, true, 0.0, 1.0), episode("vlpg_nav", "oven", 1, true, 0.0, 1.0),
      episode("frontier", "tv", 1, false, 0.0, 1.0), episode("aaa", "oven", 1, true, 0.0, 1.0),
      episode("vlpg_nav", "tv", 1, false, 0.0, 1.0)};
  records[4].perturbation = "occluded";
  const std::vector<EvalSummary> by_method = summarize_by_method(records);
  ASSERT_EQ(by_method.size(), 4u);
  EXPECT_EQ(by_method[0].method, "frontier");
  EXPECT_EQ(by_method[1].method, "vlpg_nav");
  EXPECT_EQ(by_method[1].episodes, 2);
  EXPECT_EQ(by_method[2].method, "aaa");
  EXPECT_EQ(by_method[3].method, "zzz");

  const std::vector<EvalSummary> by_object = summarize_by_method_and_object(records);
  ASSERT_EQ(by_object.size(), 5u);
  const EvalSummary* nav_tv = find_summary(by_object, "vlpg_nav", "tv");
  ASSERT_NE(nav_tv, nullptr);
  EXPECT_EQ(nav_tv->episodes, 1);
  EXPECT_EQ(find_summary(by_object, "frontier", "oven"), nullptr);

  const std::vector<EvalSummary> by_perturbation = summarize_by_method_and_perturbation(records);
  const EvalSummary* occluded = find_summary(by_perturbation, "vlpg_nav", "occluded");
  ASSERT_NE(occluded, nullptr);
  EXPECT_DOUBLE_EQ(occluded->success_rate.mean, 0.0);
  EXPECT_DOUBLE_EQ(find_summary(by_perturbation, "vlpg_nav", "nominal")->success_rate.mean, 1.0);
}

}  // namespace
}  // namespace vlpg
