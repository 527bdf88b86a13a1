#include "core/eval/suite_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/eval/suite_tables.h"

namespace vlpg {
namespace {

EpisodeRecord episode(const std::string& world, const std::string& method, bool success,
                      const std::string& object = "mug") {
  EpisodeRecord r;
  r.world = world;
  r.method = method;
  r.object = object;
  r.success = success;
  r.angular_error_deg = 0.0;
  return r;
}

TEST(SuiteStatisticsTest, EachWorldCountsOnceHoweverManyEpisodesItRan) {
  // World a: 3 successes (SAE 1); world b: 1 failure (SAE 0). Over episodes 0.75; over worlds 0.5.
  const std::vector<EpisodeRecord> records = {
      episode("a", "vlpg_nav", true), episode("a", "vlpg_nav", true),
      episode("a", "vlpg_nav", true), episode("b", "vlpg_nav", false)};
  const std::vector<SuiteSummary> s = summarize_over_worlds(records);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].worlds, 2);
  EXPECT_EQ(s[0].episodes, 4);
  EXPECT_DOUBLE_EQ(s[0].sae.mean, 0.5);
  // t(0.975, 1) * s / sqrt(2) with s = sqrt(0.5).
  ASSERT_TRUE(s[0].sae.half_width.has_value());
  EXPECT_NEAR(*s[0].sae.half_width, 12.7062 * std::sqrt(0.5) / std::sqrt(2.0), 1e-3);
}

TEST(SuiteStatisticsTest, GroupsSplitTheEpisodesAndSkipThoseWithoutGroup) {
  const std::vector<EpisodeRecord> records = {
      episode("a", "vlpg", true, "mug"), episode("a", "vlpg", false, "sofa"),
      episode("b", "vlpg", true, "mug"), episode("b", "vlpg", true, "piano")};
  const auto s = summarize_over_worlds(records, [](const EpisodeRecord& r) {
    if (r.object == "piano") return std::optional<std::string>();
    return std::optional<std::string>(r.object == "mug" ? "small" : "large");
  });
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].group, "small");
  EXPECT_EQ(s[0].worlds, 2);
  EXPECT_DOUBLE_EQ(s[0].sae.mean, 1.0);
  EXPECT_EQ(s[1].group, "large");
  EXPECT_EQ(s[1].worlds, 1);
  EXPECT_DOUBLE_EQ(s[1].sae.mean, 0.0);
  EXPECT_FALSE(s[1].sae.half_width.has_value());
}

TEST(SuiteStatisticsTest, TablesListMethodsAndWorlds) {
  const std::vector<EpisodeRecord> records = {
      episode("a", "frontier", true), episode("a", "vlpg_nav", true),
      episode("b", "frontier", false), episode("b", "vlpg_nav", true)};
  const std::string summary = suite_summary_table(records);
  EXPECT_NE(summary.find("| Frontier (Baseline 1) | 2 | 2 | 0.50 ± 6.35 |"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("| VLPG-Nav (paper) | 2 | 2 | 1.00 ± 0.00 |"), std::string::npos)
      << summary;
  const std::string worlds = suite_world_table(records);
  EXPECT_NE(worlds.find("| b | 0.00 | 1.00 |"), std::string::npos) << worlds;
  EXPECT_EQ(suite_summary_table({}), "");
  EXPECT_EQ(sae_per_world(records, "vlpg_nav").size(), 2u);
}

}  // namespace
}  // namespace vlpg
