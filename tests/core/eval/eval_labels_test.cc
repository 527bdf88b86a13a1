#include "core/eval/eval_labels.h"

#include <gtest/gtest.h>

namespace vlpg {
namespace {

std::vector<EpisodeRecord> records_of(const std::vector<std::string>& methods,
                                      const std::vector<std::string>& perturbations,
                                      const std::vector<std::string>& objects) {
  std::vector<EpisodeRecord> out;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    EpisodeRecord r;
    r.method = methods[i];
    r.perturbation = perturbations[i];
    r.object = objects[i];
    out.push_back(r);
  }
  return out;
}

TEST(EvalLabelsTest, OrdersMethodsPerturbationsAndObjects) {
  const auto records =
      records_of({"vlpg_nav_fallback", "mine", "vlpg", "frontier", "vlpg", "another"},
                 {"random_start", "nominal", "zeta", "occluded", "alpha", "nominal"},
                 {"oven", "cradle", "oven", "bar stool", "cradle", "oven"});
  EXPECT_EQ(ordered_methods(records),
            (std::vector<std::string>{"frontier", "vlpg", "vlpg_nav_fallback", "another", "mine"}));
  EXPECT_EQ(ordered_perturbations(records),
            (std::vector<std::string>{"nominal", "occluded", "random_start", "alpha", "zeta"}));
  EXPECT_EQ(ordered_objects(records), (std::vector<std::string>{"oven", "cradle", "bar stool"}));
}

TEST(EvalLabelsTest, DisplayNamesLikeThePaper) {
  EXPECT_EQ(method_display_name("frontier"), "Frontier (Baseline 1)");
  EXPECT_EQ(method_display_name("vlpg"), "VLPG (Baseline 2)");
  EXPECT_EQ(method_display_name("vlpg_centering"), "VLPG + centering (Baseline 3)");
  EXPECT_EQ(method_display_name("vlpg_nav"), "VLPG-Nav (paper)");
  EXPECT_EQ(method_display_name("vlpg_nav_fallback"), "VLPG-Nav + next cluster (ours)");
  EXPECT_EQ(method_display_name("custom"), "custom");
  EXPECT_EQ(object_display_name("bedside lamp"), "Bedside Lamp");
  EXPECT_EQ(object_display_name("buddha_statue"), "Buddha Statue");
  EXPECT_EQ(object_display_name("tv"), "Tv");
}

}  // namespace
}  // namespace vlpg
