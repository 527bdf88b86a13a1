#include "core/planning/global/a_star.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "core/map/map_io.h"
#include "core/planning/global/planner_error.h"

namespace vlpg {
namespace {

constexpr double kResolution = 0.05;

// An 80 x 60 free grid at 5 cm (4 m x 3 m) with, if 'wall', a vertical wall at column 40 and,
// if 'door_cells' > 0, a gap of that many cells centred on row 30.
OccupancyGrid wall_grid(bool wall, int door_cells) {
  OccupancyGrid grid = OccupancyGrid::filled(80, 60, kResolution, Pose2{}, 0);
  if (!wall) return grid;
  for (int y = 0; y < grid.height(); ++y) {
    if (door_cells > 0 && std::abs(y - 30) <= door_cells / 2) continue;
    grid.set_value({40, y}, OccupancyGrid::kOccupied);
  }
  return grid;
}

// True if every point sampled every resolution / 4 along every segment is in a non-lethal cell.
bool is_collision_free(const Costmap& costmap, const Path& path) {
  const double step = costmap.resolution() / 4.0;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const Eigen::Vector2d a = path.waypoints[i - 1].translation();
    const Eigen::Vector2d b = path.waypoints[i].translation();
    const int samples = static_cast<int>(std::ceil((b - a).norm() / step));
    for (int k = 0; k <= samples; ++k) {
      const double t = samples == 0 ? 0.0 : static_cast<double>(k) / samples;
      const auto cell = costmap.world_to_cell(a + t * (b - a));
      if (!cell || costmap.is_lethal(*cell)) return false;
    }
  }
  return true;
}

TEST(AStarTest, StraightLineInFreeSpaceHasExactEndpointsAndLength) {
  const Costmap costmap(wall_grid(false, 0), CostmapOptions{});
  const Pose2 start{0.525, 1.525, 0.3};
  const Pose2 goal{3.025, 1.525, -1.0};
  const Path path = plan_a_star(costmap, start, goal, GridSearchOptions{});
  ASSERT_GE(path.waypoints.size(), 2u);
  EXPECT_EQ(path.waypoints.front(), start);
  EXPECT_EQ(path.waypoints.back(), goal);
  EXPECT_NEAR(path.length_m(), 2.5, 1e-9);
  EXPECT_GT(path.expansions, 0);
  EXPECT_TRUE(is_collision_free(costmap, path));
}

TEST(AStarTest, DiagonalCostsOctileLength) {
  GridSearchOptions options;
  options.cost_weight = 0.0;
  const Costmap costmap(wall_grid(false, 0), CostmapOptions{});
  // 20 cells right and 10 up: octile length (10 + 10 sqrt 2) cells.
  const Path path = plan_a_star(costmap, {0.525, 0.525, 0.0}, {1.525, 1.025, 0.0}, options);
  EXPECT_NEAR(path.length_m(), (10.0 + 10.0 * std::numbers::sqrt2) * kResolution, 1e-9);
}

TEST(AStarTest, SameCellGivesTheTwoPoses) {
  const Costmap costmap(wall_grid(false, 0), CostmapOptions{});
  const Pose2 start{1.01, 1.01, 0.0};
  const Pose2 goal{1.04, 1.02, 1.0};
  const Path path = plan_a_star(costmap, start, goal, GridSearchOptions{});
  ASSERT_EQ(path.waypoints.size(), 2u);
  EXPECT_EQ(path.waypoints.front(), start);
  EXPECT_EQ(path.waypoints.back(), goal);
}

TEST(AStarTest, WallBlocksAndDoorLetsThrough) {
  const Pose2 left{0.5, 1.5, 0.0};
  const Pose2 right{3.5, 1.5, 0.0};
  const Costmap walled(wall_grid(true, 0), CostmapOptions{});
  EXPECT_THROW(plan_a_star(walled, left, right, GridSearchOptions{}), NoPathFound);
  // A 13-cell (0.65 m) gap leaves a 5-cell lane once inflated by the 0.2 m radius.
  const Costmap doored(wall_grid(true, 13), CostmapOptions{});
  const Path path = plan_a_star(doored, left, right, GridSearchOptions{});
  EXPECT_TRUE(is_collision_free(doored, path));
  // In a 5-cell gap the centre row is 0.15 m from the jambs, inside the 0.2 m radius.
  const Costmap narrow(wall_grid(true, 5), CostmapOptions{});
  EXPECT_THROW(plan_a_star(narrow, left, right, GridSearchOptions{}), NoPathFound);
}

TEST(AStarTest, TypedFailuresNameTheValues) {
  const Costmap costmap(wall_grid(true, 0), CostmapOptions{});
  AStar planner(costmap, GridSearchOptions{});
  const Pose2 free_pose{0.5, 1.5, 0.0};
  try {
    planner.plan({-1.25, 1.0, 0.0}, free_pose);
    FAIL();
  } catch (const StartOutsideMap& e) {
    EXPECT_NE(std::string(e.what()).find("x=-1.250"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("80x60"), std::string::npos) << e.what();
  }
  try {
    planner.plan(free_pose, {1.0, 7.5, 0.0});
    FAIL();
  } catch (const GoalOutsideMap& e) {
    EXPECT_NE(std::string(e.what()).find("y=7.500"), std::string::npos) << e.what();
  }
  EXPECT_THROW(planner.plan({NAN, 1.0, 0.0}, free_pose), StartOutsideMap);
  try {
    planner.plan({2.025, 1.0, 0.0}, free_pose);  // On the wall, cell (40, 20).
    FAIL();
  } catch (const StartOccupied& e) {
    EXPECT_EQ(e.cell(), (CellIndex{40, 20}));
    EXPECT_NE(std::string(e.what()).find("(40, 20)"), std::string::npos) << e.what();
  }
  try {
    planner.plan(free_pose, {1.925, 1.0, 0.0});  // 0.1 m from the wall: inside the radius.
    FAIL();
  } catch (const GoalOccupied& e) {
    EXPECT_EQ(e.cell(), (CellIndex{38, 20}));
    EXPECT_NE(std::string(e.what()).find("0.100 m"), std::string::npos) << e.what();
  }
  try {
    planner.plan(free_pose, {3.5, 1.5, 0.0});
    FAIL();
  } catch (const NoPathFound& e) {
    EXPECT_GT(e.expansions(), 0);
    EXPECT_NE(std::string(e.what()).find("x=3.500"), std::string::npos) << e.what();
  }
  EXPECT_THROW(planner.plan({2.025, 0.5, 0.0}, free_pose), PlannerError);  // The base catches all.
}

TEST(AStarTest, ExpansionLimitFailsWithNoPath) {
  GridSearchOptions options;
  options.max_expansions = 10;
  const Costmap costmap(wall_grid(false, 0), CostmapOptions{});
  EXPECT_THROW(plan_a_star(costmap, {0.5, 0.5, 0.0}, {3.5, 2.5, 0.0}, options), NoPathFound);
}

TEST(AStarTest, RejectsBadOptions) {
  const Costmap costmap(wall_grid(false, 0), CostmapOptions{});
  GridSearchOptions options;
  options.cost_weight = -1.0;
  EXPECT_THROW(AStar(costmap, options), std::invalid_argument);
  options = {};
  options.max_expansions = 0;
  EXPECT_THROW(AStar(costmap, options), std::invalid_argument);
}

TEST(AStarTest, ReusedPlannerRepeatsOneShotResults) {
  const Costmap costmap(wall_grid(true, 13), CostmapOptions{});
  AStar planner(costmap, GridSearchOptions{});
  const Pose2 a{0.5, 0.5, 0.0};
  const Pose2 b{3.5, 2.5, 0.0};
  const Path first = planner.plan(a, b);
  const Path back = planner.plan(b, a);
  const Path again = planner.plan(a, b);
  EXPECT_EQ(first.waypoints, again.waypoints);
  EXPECT_EQ(first.waypoints, plan_a_star(costmap, a, b, GridSearchOptions{}).waypoints);
  EXPECT_NEAR(first.search_cost, back.search_cost, 1e-9);
}

TEST(AStarTest, HousePathIsCollisionFree) {
  const OccupancyGrid grid = load_map_server_yaml(std::filesystem::path(VLPG_SHARED_DIR) /
                                                  "worlds/aws_small_house/map.yaml");
  const Costmap costmap(grid, CostmapOptions{});
  // Two free points of the house far apart.
  const Pose2 start{-4.0, -2.0, 0.0};
  const Pose2 goal{4.0, 2.0, 0.0};
  ASSERT_FALSE(costmap.is_lethal(*costmap.world_to_cell(start.translation())));
  ASSERT_FALSE(costmap.is_lethal(*costmap.world_to_cell(goal.translation())));
  const Path path = plan_a_star(costmap, start, goal, GridSearchOptions{});
  EXPECT_TRUE(is_collision_free(costmap, path));
  EXPECT_GE(path.length_m(), distance(start, goal) - 1e-9);
}

}  // namespace
}  // namespace vlpg
