#include "core/sim/reachable_cells.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace vlpg {
namespace {

// A 4 m x 2 m free map split at x = 2 m by a wall with a gap of 'gap_m' around y = 1 m.
OccupancyGrid split_room(double gap_m) {
  OccupancyGrid map = OccupancyGrid::filled(80, 40, 0.05, {0.0, 0.0, 0.0}, OccupancyGrid::kFree);
  for (int y = 0; y < 40; ++y) {
    map.set_value({0, y}, 100);
    map.set_value({79, y}, 100);
    const double at = (y + 0.5) * 0.05;
    if (std::abs(at - 1.0) > 0.5 * gap_m) map.set_value({40, y}, 100);
  }
  for (int x = 0; x < 80; ++x) {
    map.set_value({x, 0}, 100);
    map.set_value({x, 39}, 100);
  }
  return map;
}

bool reached_at(const OccupancyGrid& map, const std::vector<std::uint8_t>& reached, double x,
                double y) {
  return reached[static_cast<std::size_t>(map.linear_index(*map.world_to_cell({x, y})))] != 0;
}

TEST(ReachableCellsTest, ADoorWiderThanTheRobotJoinsTheRooms) {
  const OccupancyGrid map = split_room(0.8);
  const auto reached = reachable_cells(map, {1.0, 1.0, 0.0}, 0.2);
  EXPECT_TRUE(reached_at(map, reached, 3.0, 1.0));
  EXPECT_FALSE(reached_at(map, reached, 1.0, 0.1));  // Within the radius of the wall.
}

TEST(ReachableCellsTest, AGapNarrowerThanTheRobotDoesNot) {
  const OccupancyGrid map = split_room(0.35);
  const auto reached = reachable_cells(map, {1.0, 1.0, 0.0}, 0.2);
  EXPECT_TRUE(reached_at(map, reached, 1.5, 1.5));
  EXPECT_FALSE(reached_at(map, reached, 3.0, 1.0));
}

TEST(ReachableCellsTest, AStartWithoutClearanceReachesNothing) {
  const OccupancyGrid map = split_room(0.8);
  const auto reached = reachable_cells(map, {0.1, 1.0, 0.0}, 0.2);
  EXPECT_EQ(std::count(reached.begin(), reached.end(), 1), 0);
  const auto outside = reachable_cells(map, {-5.0, 1.0, 0.0}, 0.2);
  EXPECT_EQ(std::count(outside.begin(), outside.end(), 1), 0);
}

}  // namespace
}  // namespace vlpg
