#include "core/planning/global/theta_star.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "core/map/map_io.h"
#include "core/planning/global/a_star.h"
#include "core/planning/global/grid_search_geometry.h"
#include "core/planning/global/planner_error.h"

namespace vlpg {
namespace {

constexpr double kResolution = 0.05;
constexpr double kLengthTolerance = 1e-9;  // m.

// An 80 x 60 free grid at 5 cm with, if 'wall', a vertical wall at column 40 and, if
// 'door_cells' > 0, a gap of that many cells centred on row 30.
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

// Intermediate headings point along the arriving segment; the ends are the query poses.
void expect_headings_along_segments(const Path& path, const Pose2& start, const Pose2& goal) {
  ASSERT_GE(path.waypoints.size(), 2u);
  EXPECT_EQ(path.waypoints.front(), start);
  EXPECT_EQ(path.waypoints.back(), goal);
  for (std::size_t i = 1; i + 1 < path.waypoints.size(); ++i) {
    const Pose2& a = path.waypoints[i - 1];
    const Pose2& b = path.waypoints[i];
    EXPECT_NEAR(angle_difference(std::atan2(b.y - a.y, b.x - a.x), b.theta), 0.0, 1e-9);
  }
}

// Zero robot radius: only occupied cells are lethal, so single cells can be placed exactly.
Costmap bare_costmap(const OccupancyGrid& grid) {
  CostmapOptions options;
  options.robot_radius_m = 0.0;
  options.clearance_radius_m = 0.0;
  return Costmap(grid, options);
}

TEST(LineOfSightTest, FreeLineCostsItsLength) {
  const Costmap costmap = bare_costmap(OccupancyGrid::filled(10, 10, kResolution, Pose2{}, 0));
  EXPECT_NEAR(*line_traversal_cost(costmap, {1, 2}, {8, 5}, 1.0), std::hypot(7.0, 3.0), 1e-12);
  EXPECT_EQ(*line_traversal_cost(costmap, {3, 3}, {3, 3}, 1.0), 0.0);
}

TEST(LineOfSightTest, CornerCrossingTouchesBothSideCells) {
  // The diagonal from (0, 0) to (2, 2) passes exactly through the corners of (1, 0) and (0, 1).
  for (const CellIndex side : {CellIndex{1, 0}, CellIndex{0, 1}, CellIndex{2, 1}}) {
    OccupancyGrid grid = OccupancyGrid::filled(4, 4, kResolution, Pose2{}, 0);
    grid.set_value(side, OccupancyGrid::kOccupied);
    const Costmap costmap = bare_costmap(grid);
    EXPECT_FALSE(line_traversal_cost(costmap, {0, 0}, {2, 2}, 0.0)) << side.x << "," << side.y;
    EXPECT_FALSE(line_traversal_cost(costmap, {2, 2}, {0, 0}, 0.0)) << side.x << "," << side.y;
  }
  OccupancyGrid grid = OccupancyGrid::filled(4, 4, kResolution, Pose2{}, 0);
  grid.set_value({3, 0}, OccupancyGrid::kOccupied);  // Off the line.
  EXPECT_TRUE(line_traversal_cost(bare_costmap(grid), {0, 0}, {2, 2}, 0.0));
}

TEST(LineOfSightTest, ShallowLineTouchesEveryCrossedCell) {
  // From (0, 0) to (5, 2) the segment crosses y = 1 at x = 1.75 (column 1) and y = 2 at x = 4.25.
  OccupancyGrid grid = OccupancyGrid::filled(6, 3, kResolution, Pose2{}, 0);
  grid.set_value({1, 1}, OccupancyGrid::kOccupied);
  EXPECT_FALSE(line_traversal_cost(bare_costmap(grid), {0, 0}, {5, 2}, 0.0));
  grid.set_value({1, 1}, OccupancyGrid::kFree);
  grid.set_value({1, 2}, OccupancyGrid::kOccupied);
  EXPECT_TRUE(line_traversal_cost(bare_costmap(grid), {0, 0}, {5, 2}, 0.0));
}

TEST(ThetaStarTest, FreeSpaceGivesTheStraightSegment) {
  const Costmap costmap(wall_grid(false, 0), CostmapOptions{});
  const Pose2 start{0.525, 0.525, 0.0};
  const Pose2 goal{3.525, 2.025, 0.5};
  const Path path = plan_theta_star(costmap, start, goal, GridSearchOptions{});
  ASSERT_EQ(path.waypoints.size(), 2u);
  expect_headings_along_segments(path, start, goal);
  EXPECT_NEAR(path.length_m(), distance(start, goal), 1e-9);
  EXPECT_LT(path.length_m(),
            plan_a_star(costmap, start, goal, GridSearchOptions{}).length_m() - 0.1);
}

TEST(ThetaStarTest, OffCentreEndpointsStayExact) {
  const Costmap costmap(wall_grid(true, 13), CostmapOptions{});
  const Pose2 start{0.51, 0.33, 2.0};
  const Pose2 goal{3.47, 2.61, -2.5};
  const Path path = plan_theta_star(costmap, start, goal, GridSearchOptions{});
  expect_headings_along_segments(path, start, goal);
  EXPECT_TRUE(is_collision_free(costmap, path));
}

TEST(ThetaStarTest, SameCellAndSamePose) {
  const Costmap costmap(wall_grid(false, 0), CostmapOptions{});
  const Pose2 pose{1.01, 1.01, 0.7};
  const Path path = plan_theta_star(costmap, pose, pose, GridSearchOptions{});
  ASSERT_EQ(path.waypoints.size(), 2u);
  EXPECT_EQ(path.waypoints.front(), pose);
  EXPECT_EQ(path.waypoints.back(), pose);
  EXPECT_EQ(path.length_m(), 0.0);
}

TEST(ThetaStarTest, WallBlocksAndDoorLetsThrough) {
  const Pose2 left{0.5, 0.5, 0.0};
  const Pose2 right{3.5, 2.5, 0.0};
  const Costmap walled(wall_grid(true, 0), CostmapOptions{});
  EXPECT_THROW(plan_theta_star(walled, left, right, GridSearchOptions{}), NoPathFound);
  const Costmap doored(wall_grid(true, 13), CostmapOptions{});
  const Path path = plan_theta_star(doored, left, right, GridSearchOptions{});
  EXPECT_TRUE(is_collision_free(doored, path));
  // Any-angle shortest path: the two cell centres at the ends and a turn or two at the door.
  GridSearchOptions shortest;
  shortest.cost_weight = 0.0;
  const Path straight = plan_theta_star(doored, left, right, shortest);
  EXPECT_TRUE(is_collision_free(doored, straight));
  EXPECT_LE(straight.waypoints.size(), 6u);
  // In a 5-cell gap the centre row is 0.15 m from the jambs, inside the 0.2 m radius.
  const Costmap narrow(wall_grid(true, 5), CostmapOptions{});
  EXPECT_THROW(plan_theta_star(narrow, left, right, GridSearchOptions{}), NoPathFound);
}

TEST(ThetaStarTest, TypedFailuresNameTheValues) {
  const Costmap costmap(wall_grid(true, 0), CostmapOptions{});
  ThetaStar planner(costmap, GridSearchOptions{});
  const Pose2 free_pose{0.5, 1.5, 0.0};
  EXPECT_THROW(planner.plan({4.5, 1.0, 0.0}, free_pose), StartOutsideMap);
  EXPECT_THROW(planner.plan(free_pose, {1.0, -0.01, 0.0}), GoalOutsideMap);
  EXPECT_THROW(planner.plan(free_pose, {1.0, INFINITY, 0.0}), GoalOutsideMap);
  try {
    planner.plan({2.075, 1.0, 0.0}, free_pose);  // 0.05 m right of the wall.
    FAIL();
  } catch (const StartOccupied& e) {
    EXPECT_EQ(e.cell(), (CellIndex{41, 20}));
    EXPECT_NE(std::string(e.what()).find("0.050 m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("radius 0.200 m"), std::string::npos) << e.what();
  }
  try {
    planner.plan(free_pose, {2.025, 2.0, 0.0});
    FAIL();
  } catch (const GoalOccupied& e) {
    EXPECT_EQ(e.cell(), (CellIndex{40, 40}));
  }
  try {
    planner.plan(free_pose, {3.5, 0.5, 0.0});
    FAIL();
  } catch (const NoPathFound& e) {
    EXPECT_EQ(e.goal(), (Pose2{3.5, 0.5, 0.0}));
    EXPECT_NE(std::string(e.what()).find("unreachable"), std::string::npos) << e.what();
  }
}

TEST(ThetaStarTest, UnknownCellsBlockOrPassAsConfigured) {
  OccupancyGrid grid = wall_grid(false, 0);
  for (int y = 0; y < grid.height(); ++y) grid.set_value({40, y}, OccupancyGrid::kUnknown);
  const Pose2 left{0.525, 1.525, 0.0};  // Cell centres.
  const Pose2 right{3.525, 1.525, 0.0};
  CostmapOptions options;
  options.unknown_is_obstacle = true;
  EXPECT_THROW(plan_theta_star(Costmap(grid, options), left, right, GridSearchOptions{}),
               NoPathFound);
  options.unknown_is_obstacle = false;
  const Path path = plan_theta_star(Costmap(grid, options), left, right, GridSearchOptions{});
  EXPECT_NEAR(path.length_m(), 3.0, 1e-9);
}

class HouseTest : public ::testing::Test {
 protected:
  static constexpr int kQueries = 60;

  void SetUp() override {
    grid_ = std::make_unique<OccupancyGrid>(load_map_server_yaml(
        std::filesystem::path(VLPG_SHARED_DIR) / "worlds/aws_small_house/map.yaml"));
    costmap_ = std::make_unique<Costmap>(*grid_, CostmapOptions{});
  }

  // 'kQueries' seeded start/goal pairs at random non-lethal cells (centres, random headings)
  // that A* can join with 'options'.
  std::vector<std::pair<Pose2, Pose2>> feasible_queries(const GridSearchOptions& options) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> x(0, costmap_->width() - 1);
    std::uniform_int_distribution<int> y(0, costmap_->height() - 1);
    std::uniform_real_distribution<double> heading(-kPi, kPi);
    const auto random_pose = [&] {
      while (true) {
        const CellIndex c{x(rng), y(rng)};
        if (costmap_->is_lethal(c)) continue;
        const Eigen::Vector2d p = costmap_->cell_center(c);
        return Pose2{p.x(), p.y(), heading(rng)};
      }
    };
    AStar a_star(*costmap_, options);
    std::vector<std::pair<Pose2, Pose2>> queries;
    while (queries.size() < kQueries) {
      const Pose2 start = random_pose();
      const Pose2 goal = random_pose();
      try {
        a_star.plan(start, goal);
        queries.emplace_back(start, goal);
      } catch (const NoPathFound&) {
      }
    }
    return queries;
  }

  // Theta* keeps path 2 only when it costs no more than path 1, so its cost never exceeds
  // A*'s; with cost_weight 0 the cost is the length. With cost_weight > 0 a cheaper path can be
  // geometrically longer (a wider berth), but never longer than A*'s cost, which bounds it.
  void expect_no_worse_than_a_star(const GridSearchOptions& options) {
    AStar a_star(*costmap_, options);
    ThetaStar theta_star(*costmap_, options);
    for (const auto& [start, goal] : feasible_queries(options)) {
      const Path reference = a_star.plan(start, goal);
      const Path path = theta_star.plan(start, goal);
      expect_headings_along_segments(path, start, goal);
      EXPECT_TRUE(is_collision_free(*costmap_, path));
      EXPECT_TRUE(is_collision_free(*costmap_, reference));
      EXPECT_LE(path.search_cost, reference.search_cost + kLengthTolerance);
      EXPECT_LE(path.length_m(), reference.search_cost + kLengthTolerance);
      if (options.cost_weight == 0.0) {
        EXPECT_LE(path.length_m(), reference.length_m() + kLengthTolerance)
            << "from (" << start.x << ", " << start.y << ") to (" << goal.x << ", " << goal.y
            << ")";
      }
    }
  }

  std::unique_ptr<OccupancyGrid> grid_;
  std::unique_ptr<Costmap> costmap_;
};

TEST_F(HouseTest, NeverLongerThanAStarForShortestPaths) {
  GridSearchOptions options;
  options.cost_weight = 0.0;
  expect_no_worse_than_a_star(options);
}

TEST_F(HouseTest, NeverCostlierThanAStarWithDefaultCostWeight) {
  expect_no_worse_than_a_star(GridSearchOptions{});
}

TEST_F(HouseTest, NeverCostlierThanAStarWithHeavyCostWeight) {
  GridSearchOptions options;
  options.cost_weight = 5.0;
  expect_no_worse_than_a_star(options);
}

TEST_F(HouseTest, ReusedPlannerRepeatsOneShotResults) {
  ThetaStar planner(*costmap_, GridSearchOptions{});
  const auto queries = feasible_queries(GridSearchOptions{});
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& [start, goal] = queries[i];
    const Path reused = planner.plan(start, goal);
    const Path fresh = plan_theta_star(*costmap_, start, goal, GridSearchOptions{});
    EXPECT_EQ(reused.waypoints, fresh.waypoints);
    EXPECT_EQ(reused.expansions, fresh.expansions);
  }
}

}  // namespace
}  // namespace vlpg
