#include "server/cli/explore_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "db/graph_store.h"
#include "tests/db/db_test_util.h"

namespace vlpg::server {
namespace {

const std::filesystem::path kDefaultWorld =
    std::filesystem::path(VLPG_SOURCE_DIR) / "server/worlds/two_bedroom_house";

// A room of a shipped world: an axis-aligned box of the map frame, m.
struct Room {
  std::string name;
  double x0, y0, x1, y1;
  // Seen through its door only: no node inside, its unseen part given up with a reason.
  bool through_door = false;
  bool contains(const Pose2& p) const { return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1; }
};

struct ShippedWorld {
  std::string name;
  std::filesystem::path dir;
  std::optional<Pose2> start;  // Unset: the default world's evaluation start.
  double free_m2;              // Free area the exploration must map at least 90% of, m^2.
  std::vector<Room> rooms;
};

// Issue 18: every room of both shipped worlds gets camera views. The default house's rooms are
// those of house.json (the nursery, x > 7.2 and y > 6.9, behind its open 1.0 m door, had none);
// the AWS small house's are read off its map.pgm.
std::vector<ShippedWorld> shipped_worlds() {
  return {{"two_bedroom_house",
           kDefaultWorld,
           std::nullopt,
           86.7,  // server/worlds/README.md.
           {{"living room", 0.0, 0.0, 6.5, 5.5},
            {"kitchen and dining room", 6.5, 0.0, 12.0, 5.5},
            {"hallway", 0.0, 5.5, 12.0, 6.9},
            {"main bedroom", 0.0, 6.9, 4.8, 10.0},
            // Known gap: its 0.95 m door is looked through from the hallway, and what a
            // bathtub and a washing machine hide stays given up (docs/navigation.md).
            {"bathroom", 4.8, 6.9, 7.2, 10.0, true},
            {"nursery", 7.2, 6.9, 12.0, 10.0}}},
          {"aws_small_house",
           std::filesystem::path(VLPG_SHARED_DIR) / "worlds/aws_small_house",
           Pose2{0.0, 0.0, 0.0},
           150.0,
           {{"bedroom", -9.3, -1.4, -2.7, 3.1},
            {"south-west room", -9.3, -5.5, -2.7, -1.6},
            {"fitness room", -2.3, 0.5, 4.6, 5.5},
            {"living room", -2.3, -5.5, 4.6, -0.5},
            {"kitchen and dining room", 4.8, -4.7, 9.3, 3.1}}}};
}

class ExploreShippedWorldTest : public ::testing::TestWithParam<ShippedWorld> {};

TEST_P(ExploreShippedWorldTest, EveryRoomGetsCameraViewsAndGapsSayWhy) {
  const ShippedWorld& w = GetParam();
  vlpg::testing::TempDir dir;
  const std::filesystem::path db = dir.file("explore.db");
  ExploreCommandOptions options;
  options.start = w.start;
  // Kept after the test for a look: the known map, the trajectory and the nodes.
  options.png = std::filesystem::temp_directory_path() / ("vlpg_explore_" + w.name + ".png");
  std::ostringstream progress;
  const ExploreReport report = explore_into_store(w.dir, db, options, progress);
  const SimulatedExplorationResult& r = report.exploration;
  std::printf(
      "[ %s ] %lld nodes, %.1f m^2 explored, %.0f nodes per 100 m^2, sim %.1f s, wall %.1f s, "
      "%.1f m driven, %lld collisions, picture %s\n",
      w.name.c_str(), static_cast<long long>(report.nodes_added), r.explored_m2,
      report.nodes_per_100m2, r.robot_time_s, r.wall_s, r.driven_m,
      static_cast<long long>(r.collisions), report.png.string().c_str());
  std::printf(
      "[ %s ] camera saw %.1f%% of the connected free space, %lld coverage viewpoints, %zu "
      "patches given up\n",
      w.name.c_str(), 100.0 * r.seen_fraction, static_cast<long long>(r.coverage_goals),
      r.given_up.size());
  for (const CoverageGap& g : r.given_up) {
    std::printf("[ %s ]   gave up %.2f m^2 at (%.2f, %.2f): %s\n", w.name.c_str(), g.area_m2,
                g.aim.x(), g.aim.y(), g.reason.c_str());
    EXPECT_FALSE(g.reason.empty());
    EXPECT_GT(g.area_m2, 0.0);
  }

  EXPECT_EQ(r.stop, ExplorationStop::kNoReachableFrontier) << r.reason;
  EXPECT_GT(r.reachable_free_cells, 0);
  EXPECT_GT(r.seen_fraction, 0.9);
  EXPECT_LE(r.seen_fraction, 1.0);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.explored_m2, 0.9 * w.free_m2);
  EXPECT_LT(r.wall_s, 120.0);
  EXPECT_GT(report.nodes_added, 100);
  EXPECT_EQ(report.graph_nodes, report.nodes_added);
  EXPECT_TRUE(std::filesystem::exists(report.png));
  EXPECT_NE(progress.str().find('\r'), std::string::npos);
  EXPECT_NE(progress.str().find("nodes per 100 m^2"), std::string::npos);

  GraphStore store = GraphStore::open(db);
  const SiteId site = store.ensure_site(w.name);
  const GraphId graph_id = store.ensure_graph(site, report.encoder_id);
  PoseGraphOptions graph_options;
  graph_options.encoder_id = report.encoder_id;
  graph_options.dim = 512;
  const PoseGraph graph = store.load_graph(graph_id, graph_options);
  EXPECT_EQ(static_cast<std::int64_t>(graph.size()), report.nodes_added);
  EXPECT_EQ(graph.edges().size() + 1, graph.size());  // An odometry chain.
  for (const Room& room : w.rooms) {
    const auto nodes = std::count_if(graph.nodes().begin(), graph.nodes().end(),
                                     [&](const Node& n) { return room.contains(n.pose); });
    std::printf("[ %s ] %s: %lld nodes\n", w.name.c_str(), room.name.c_str(),
                static_cast<long long>(nodes));
    if (!room.through_door) {
      EXPECT_GE(nodes, 10) << room.name;
      continue;
    }
    const auto listed =
        std::count_if(r.given_up.begin(), r.given_up.end(), [&](const CoverageGap& g) {
          return room.contains({g.aim.x(), g.aim.y(), 0.0});
        });
    EXPECT_TRUE(nodes > 0 || listed > 0) << room.name;
  }
  const std::optional<OccupancyGrid> explored = store.load_map(site, "explored");
  ASSERT_TRUE(explored.has_value());
  EXPECT_EQ(*explored, r.known_map);
  EXPECT_TRUE(store.load_map(site, "map").has_value());
}

INSTANTIATE_TEST_SUITE_P(BothShippedWorlds, ExploreShippedWorldTest,
                         ::testing::ValuesIn(shipped_worlds()),
                         [](const ::testing::TestParamInfo<ShippedWorld>& world) {
                           return world.param.name;
                         });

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
