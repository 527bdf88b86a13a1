// The real perception path end to end with the shipped sim_clip model: exploration embeds the
// rendered frames with the image tower, the mission queries the graph through the text tower and
// detects with MaskCLIP boxes on the frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "core/eval/eval_method.h"
#include "server/cli/eval_command.h"
#include "server/cli/explore_command.h"
#include "tests/db/db_test_util.h"

namespace vlpg::server {
namespace {

const std::filesystem::path kDefaultWorld =
    std::filesystem::path(VLPG_SOURCE_DIR) / "server/worlds/two_bedroom_house";
constexpr double kExploreSeconds = 60.0;  // Robot time: the hallway and the rooms off it.
// In the living room, off the hallway; seed 1 finds it with the shipped model (9137 steps).
// After this exploration, with `vlpg-nav eval --perception clip --methods vlpg_nav --seed 1`,
// coffee table and sofa were found; bed, refrigerator and stove (rooms this 60 s exploration
// barely sees) were not, and neither was the television.
constexpr char kObject[] = "coffee table";

TEST(ClipPathTest, ExploresPartOfTheHouseAndFindsAnObjectWithAMission) {
  vlpg::testing::TempDir dir;
  const std::filesystem::path db = dir.file("clip.db");
  ExploreCommandOptions explore;
  explore.perception.kind = "clip";
  explore.exploration.max_robot_time_s = kExploreSeconds;
  explore.png = dir.file("explore.png");
  std::ostringstream progress;
  const ExploreReport report = explore_into_store(kDefaultWorld, db, explore, progress);
  EXPECT_EQ(report.encoder_id.rfind("clip:vit", 0), 0u) << report.encoder_id;
  EXPECT_GT(report.nodes_added, 10);

  EvalCommandOptions eval;
  eval.world = kDefaultWorld;
  eval.out = dir.file("eval");
  eval.db = db;  // The graph just explored: eval does not explore again.
  eval.methods = {EvalMethod::kVlpgNav};
  eval.objects = {kObject};
  eval.perturbations = {Perturbation::kNominal};
  eval.episodes = 1;
  eval.seed = 1;  // A tuning seed; reports use >= 1000.
  eval.jobs = 1;
  eval.max_episode_figures = 0;
  eval.perception.kind = "clip";
  const std::vector<EpisodeRecord> records = run_eval(eval, progress);
  ASSERT_EQ(records.size(), 1u) << progress.str();
  EXPECT_TRUE(records[0].success) << records[0].outcome << "\n" << progress.str();
  EXPECT_EQ(records[0].outcome, "succeeded");
  // The mission itself confirmed a detection: eval's success reads only the end pose, which an
  // aborted mission can also end on (MaskCLIP scores once never reached min_detection_score).
  EXPECT_TRUE(records[0].pixel_error_px.has_value()) << "no detection confirmed";
}

}  // namespace
}  // namespace vlpg::server
