// The objects an evaluation runs: those no reachable pose sees are skipped with the reason.
#include "server/cli/eval_command.h"

#include <gtest/gtest.h>

#include "server/cli/eval_report_markdown.h"
#include "tests/core/sim/closet_room.h"

namespace vlpg::server {
namespace {

constexpr auto box = testing::square_box;

// A sofa in the open, a vacuum cleaner in the closed closet and a smoke detector on the ceiling
// above what the 0.6 m camera sees within 4 m.
World world() {
  return testing::closet_room({box("sofa", 3.0, 0.6, 0.8, 0.0, 0.85),
                               box("vacuum cleaner", 5.5, 3.5, 0.3, 0.0, 1.1),
                               box("smoke detector", 3.0, 2.0, 0.15, 3.7, 3.75)});
}

TEST(EvalCommandObjectsTest, SkipsObjectsNoReachablePoseSeesWithTheReason) {
  EvalCommandOptions o;
  o.objects = {"sofa", "vacuum cleaner", "smoke detector", "piano"};
  std::vector<std::string> skipped;
  const std::vector<std::string> run = evaluable_objects(o, world(), {1.0, 1.0, 0.0}, skipped);
  EXPECT_EQ(run, std::vector<std::string>{"sofa"});
  ASSERT_EQ(skipped.size(), 3u);
  EXPECT_EQ(skipped[0].rfind("vacuum cleaner: no reachable pose within 4 m", 0), 0u) << skipped[0];
  EXPECT_EQ(skipped[1].rfind("smoke detector: no reachable pose", 0), 0u) << skipped[1];
  EXPECT_EQ(skipped[2], "piano: the world holds no instance of it");
}

TEST(EvalCommandObjectsTest, AllObjectsSkipsTheUnfindableCategoriesToo) {
  EvalCommandOptions o;
  o.all_objects = true;
  std::vector<std::string> skipped;
  EXPECT_EQ(evaluable_objects(o, world(), {1.0, 1.0, 0.0}, skipped),
            std::vector<std::string>{"sofa"});
  EXPECT_EQ(skipped.size(), 2u);
}

TEST(EvalCommandObjectsTest, TheReportListsTheSkippedObjects) {
  EpisodeRecord r;
  r.world = "room";
  r.method = "vlpg";
  r.object = "sofa";
  r.perturbation = "nominal";
  const std::string md =
      eval_report_markdown({r}, {"vlpg-nav eval"}, {}, {"vacuum cleaner: no reachable pose"});
  EXPECT_NE(md.find("Objects not evaluated"), std::string::npos);
  EXPECT_NE(md.find("- vacuum cleaner: no reachable pose\n"), std::string::npos) << md;
}

}  // namespace
}  // namespace vlpg::server
