#include "core/planning/local/collision_probability.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/map/occupancy_grid.h"

namespace vlpg {
namespace {

// A 4 m x 4 m free room, 0.05 m cells, with a wall along x = 2 m.
OccupancyGrid room_with_wall() {
  OccupancyGrid grid = OccupancyGrid::filled(80, 80, 0.05, {}, OccupancyGrid::kFree);
  for (int y = 0; y < 80; ++y) grid.set_value({40, y}, OccupancyGrid::kOccupied);
  return grid;
}

// A straight trajectory along y at 'x', 41 samples.
Trajectory line_at(double x) {
  Trajectory t;
  for (int k = 0; k <= 40; ++k) t.push_back({0.1 * k, {x, 0.5 + 0.05 * k, 0.0}, 0.5, 0.0});
  return t;
}

TEST(CollisionProbabilityTest, IsAProbabilityFallingWithClearance) {
  double previous = 1.0;
  for (double c = -0.3; c <= 0.3; c += 0.01) {
    const double p = collision_probability(c, 0.05);
    ASSERT_GE(p, 0.0);
    ASSERT_LE(p, 1.0);
    ASSERT_LE(p, previous);
    previous = p;
  }
  EXPECT_NEAR(collision_probability(0.0, 0.05), 0.5, 1e-12);
  EXPECT_LT(collision_probability(0.3, 0.05), 1e-8);
}

TEST(CollisionProbabilityTest, SurvivalIsInUnitIntervalNonIncreasingAndFallsNearWalls) {
  const OccupancyGrid grid = room_with_wall();
  const DistanceField field(grid, {});
  std::vector<double> near_survival;
  std::vector<double> far_survival;
  double previous_last = 0.0;
  for (double x = 1.65; x >= 0.8; x -= 0.05) {
    std::vector<double> survival;
    segment_survival(line_at(x), field, 0.2, {}, 4, &survival);
    ASSERT_EQ(survival.size(), 4u);
    for (std::size_t i = 0; i < survival.size(); ++i) {
      ASSERT_GE(survival[i], 0.0);
      ASSERT_LE(survival[i], 1.0);
      if (i > 0) {
        ASSERT_LE(survival[i], survival[i - 1]);
      }
    }
    // Farther from the wall, more likely to survive.
    ASSERT_GE(survival.back(), previous_last) << x;
    previous_last = survival.back();
  }
  std::vector<double> close;
  segment_survival(line_at(1.85), field, 0.2, {}, 4, &close);
  EXPECT_LT(close.back(), 0.01);
  EXPECT_GT(previous_last, 0.999);
}

TEST(CollisionProbabilityTest, SurvivalDropsInTheSegmentThatNearsTheWall) {
  const OccupancyGrid grid = room_with_wall();
  const DistanceField field(grid, {});
  Trajectory t;  // Moves from x = 0.5 towards the wall at x = 2.
  for (int k = 0; k <= 40; ++k) t.push_back({0.1 * k, {0.5 + 0.035 * k, 2.0, 0.0}, 0.35, 0.0});
  std::vector<double> survival;
  segment_survival(t, field, 0.2, {}, 4, &survival);
  EXPECT_GT(survival[0], 0.999);
  EXPECT_LT(survival[3], 0.5);
}

TEST(CollisionProbabilityTest, ValidateNamesTheField) {
  CollisionProbabilityOptions options;
  options.pose_sigma_m = 0.0;
  try {
    options.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pose_sigma_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vlpg
