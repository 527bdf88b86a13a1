#include "server/cli/explore_command.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "db/graph_store.h"
#include "tests/db/db_test_util.h"

namespace vlpg::server {
namespace {

const std::filesystem::path kDefaultWorld =
    std::filesystem::path(VLPG_SOURCE_DIR) / "server/worlds/two_bedroom_house";

TEST(ExploreCommandTest, ExploresTheDefaultWorldIntoTheStore) {
  vlpg::testing::TempDir dir;
  const std::filesystem::path db = dir.file("explore.db");
  ExploreCommandOptions options;
  // Kept after the test for a look: the known map, the trajectory and the nodes.
  options.png = std::filesystem::temp_directory_path() / "vlpg_explore_two_bedroom_house.png";
  std::ostringstream progress;
  const ExploreReport report = explore_into_store(kDefaultWorld, db, options, progress);
  const SimulatedExplorationResult& r = report.exploration;
  std::printf(
      "[ two_bedroom_house ] %lld nodes, %.1f m^2 explored, %.0f nodes per 100 m^2, sim %.1f s, "
      "wall %.1f s, %.1f m driven, %lld collisions, picture %s\n",
      static_cast<long long>(report.nodes_added), r.explored_m2, report.nodes_per_100m2,
      r.robot_time_s, r.wall_s, r.driven_m, static_cast<long long>(r.collisions),
      report.png.string().c_str());

  EXPECT_EQ(r.stop, ExplorationStop::kNoReachableFrontier);
  // Issue 18: the nursery (x > 7.2, y > 6.9) behind its open 1.0 m door is mapped through the
  // door; the camera must look in, or the exploration must say it gave up on it and why.
  std::printf(
      "[ two_bedroom_house ] camera saw %.1f%% of the connected free space, %lld coverage "
      "viewpoints, %zu patches given up\n",
      100.0 * r.seen_fraction, static_cast<long long>(r.coverage_goals), r.given_up.size());
  EXPECT_GT(r.reachable_free_cells, 0);
  EXPECT_GT(r.seen_fraction, 0.85);
  EXPECT_LE(r.seen_fraction, 1.0);
  const auto in_nursery = [](const Eigen::Vector2d& p) { return p.x() > 7.2 && p.y() > 6.9; };
  bool nursery_seen = false;
  for (const Pose2& p : r.trajectory) nursery_seen = nursery_seen || in_nursery(p.translation());
  bool nursery_given_up = false;
  for (const CoverageGap& g : r.given_up) {
    EXPECT_FALSE(g.reason.empty());
    if (in_nursery(g.aim)) {
      nursery_given_up = true;
      std::printf("[ two_bedroom_house ] nursery given up: %s\n", g.reason.c_str());
    }
  }
  EXPECT_TRUE(nursery_seen || nursery_given_up);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.explored_m2, 0.9 * 86.7);  // server/worlds/README.md: 86.7 m^2 free.
  EXPECT_LT(r.wall_s, 60.0);
  EXPECT_GT(report.nodes_added, 100);
  EXPECT_EQ(report.graph_nodes, report.nodes_added);
  EXPECT_TRUE(std::filesystem::exists(report.png));
  EXPECT_NE(progress.str().find('\r'), std::string::npos);
  EXPECT_NE(progress.str().find("nodes per 100 m^2"), std::string::npos);

  GraphStore store = GraphStore::open(db);
  const SiteId site = store.ensure_site("two_bedroom_house");
  const GraphId graph_id = store.ensure_graph(site, report.encoder_id);
  PoseGraphOptions graph_options;
  graph_options.encoder_id = report.encoder_id;
  graph_options.dim = 512;
  const PoseGraph graph = store.load_graph(graph_id, graph_options);
  EXPECT_EQ(static_cast<std::int64_t>(graph.size()), report.nodes_added);
  EXPECT_EQ(graph.edges().size() + 1, graph.size());  // An odometry chain.
  const std::optional<OccupancyGrid> explored = store.load_map(site, "explored");
  ASSERT_TRUE(explored.has_value());
  EXPECT_EQ(*explored, r.known_map);
  EXPECT_TRUE(store.load_map(site, "map").has_value());
}

TEST(ExploreCommandTest, RejectsBadOptions) {
  ExploreCommandOptions options;
  options.batch_nodes = 0;
  EXPECT_THROW(options.validate(), std::invalid_argument);
  options = {};
  options.novelty_eps = 1.5;
  EXPECT_THROW(options.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg::server
