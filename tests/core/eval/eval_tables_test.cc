#include "core/eval/eval_tables.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vlpg {
namespace {

EpisodeRecord episode(const std::string& method, const std::string& object,
                      const std::string& perturbation, std::uint64_t seed, bool success,
                      double angular_error_deg, std::optional<double> pixel_error_px) {
  EpisodeRecord r;
  r.method = method;
  r.object = object;
  r.perturbation = perturbation;
  r.seed = seed;
  r.success = success;
  r.angular_error_deg = angular_error_deg;
  r.pixel_error_px = pixel_error_px;
  r.path_length_m = 4.0;
  r.sim_time_s = 30.0;
  r.replans = 1;
  r.clusters_tried = 1;
  return r;
}

// VLPG-Nav sees the oven in both seeds (pixel errors 20 and 24, angles 20 and 24 degrees);
// frontier never detects it. Both find the bar stool head-on in seed 1 only.
std::vector<EpisodeRecord> records() {
  return {episode("vlpg_nav", "oven", "nominal", 1, true, 20.0, 20.0),
          episode("vlpg_nav", "oven", "occluded", 2, true, 24.0, 24.0),
          episode("frontier", "oven", "nominal", 1, false, 180.0, std::nullopt),
          episode("frontier", "oven", "occluded", 2, false, 180.0, std::nullopt),
          episode("vlpg_nav", "bar stool", "nominal", 1, true, 0.0, 3.0),
          episode("vlpg_nav", "bar stool", "occluded", 2, false, 90.0, std::nullopt),
          episode("frontier", "bar stool", "nominal", 1, true, 0.0, 15.0),
          episode("frontier", "bar stool", "occluded", 2, false, 180.0, std::nullopt)};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(EvalTablesTest, FormatInterval) {
  EXPECT_EQ(format_interval(MeanInterval{0.853, 0.0412, 3}, 2), "0.85 ± 0.04");
  EXPECT_EQ(format_interval(MeanInterval{0.853, std::nullopt, 1}, 2), "0.85");
  EXPECT_EQ(format_interval(MeanInterval{-0.001, std::nullopt, 1}, 2), "0.00");
}

TEST(EvalTablesTest, PixelErrorTableIsPaperTableOne) {
  const std::string t = pixel_error_table(records());
  EXPECT_TRUE(contains(t, "| Object Prompts | Frontier (Baseline 1) | VLPG-Nav (paper) |\n"));
  EXPECT_TRUE(contains(t, "| Oven | - | 22 |\n")) << t;
  EXPECT_TRUE(contains(t, "| Bar Stool | 15 | 3 |\n")) << t;
  EXPECT_LT(t.find("Oven"), t.find("Bar Stool"));  // The runner's object order.
  EXPECT_EQ(pixel_error_table({}), "");
}

TEST(EvalTablesTest, AngularErrorTableEndsWithSae) {
  const std::string t = angular_error_table(records());
  EXPECT_TRUE(contains(t, "| Oven | - | 22.00 |\n")) << t;
  EXPECT_TRUE(contains(t, "| Bar Stool | 0.00 | 0.00 |\n")) << t;
  // SAE per seed: frontier 0.5 and 0 -> 0.25 +- 12.7062 * 0.3536 / 1.4142 = 3.18;
  // VLPG-Nav (exp(-(20/90)^2) + 1) / 2 = 0.976 and exp(-(24/90)^2) / 2 = 0.466 -> 0.72 +- 3.24.
  const double nav1 = (std::exp(-std::pow(20.0 / 90.0, 2)) + 1.0) / 2.0;
  const double nav2 = std::exp(-std::pow(24.0 / 90.0, 2)) / 2.0;
  char expected[128];
  std::snprintf(expected, sizeof(expected), "| **SAE (↑)** | **0.25 ± 3.18** | **%.2f ± %.2f** |\n",
                (nav1 + nav2) / 2.0, 12.7062 * std::abs(nav1 - nav2) / 2.0);
  EXPECT_TRUE(contains(t, expected)) << t << "\nexpected " << expected;
  EXPECT_GT(t.find("SAE"), t.find("Bar Stool"));
}

TEST(EvalTablesTest, SummaryTableHasOneRowPerMethod) {
  const std::string t = summary_table(records());
  EXPECT_TRUE(contains(t, "| Method | Episodes | Seeds | SAE (↑) | Success rate |"));
  EXPECT_TRUE(contains(t,
                       "| Frontier (Baseline 1) | 4 | 2 | 0.25 ± 3.18 | 0.25 ± 3.18 | "
                       "4.0 ± 0.0 | 30.0 ± 0.0 | 1.00 ± 0.00 | 1.00 ± 0.00 |\n"))
      << t;
  EXPECT_TRUE(contains(t, "| VLPG-Nav (paper) | 4 | 2 |"));
  EXPECT_LT(t.find("Frontier"), t.find("VLPG-Nav"));
}

TEST(EvalTablesTest, PerturbationTableRowsArePerturbations) {
  std::vector<EpisodeRecord> r = records();
  r.push_back(episode("vlpg_nav", "oven", "random_start", 1, true, 0.0, 0.0));
  const std::string t = perturbation_table(r);
  EXPECT_TRUE(contains(t, "| Perturbation | Frontier (Baseline 1) | VLPG-Nav (paper) |\n"));
  // Every nominal episode ran with seed 1: one seed, so no interval. Frontier: one success at
  // 0 deg of two; VLPG-Nav: (exp(-(20/90)^2) + 1) / 2 = 0.98.
  EXPECT_TRUE(contains(t, "| nominal | 0.50 | 0.98 |\n")) << t;
  EXPECT_TRUE(contains(t, "| random_start | - | 1.00 |\n")) << t;
  EXPECT_LT(t.find("nominal"), t.find("occluded"));
  EXPECT_LT(t.find("occluded"), t.find("random_start"));
}

}  // namespace
}  // namespace vlpg
