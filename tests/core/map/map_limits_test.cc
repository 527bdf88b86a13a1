#include "core/map/map_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace vlpg {
namespace {

// The field and message of the first violation, or "" when the map is within the limits.
std::string field_of(int width, int height, double resolution, Pose2 origin) {
  const auto v = check_map_limits(width, height, resolution, origin);
  return v ? v->field : "";
}

TEST(MapLimitsTest, AcceptsHouseMapsAndTheirCorners) {
  EXPECT_EQ(field_of(264, 224, 0.05, {-6.6, -5.6, 0.0}), "");
  EXPECT_EQ(field_of(1, 1, 1e-3, {0.0, 0.0, 0.0}), "");
  EXPECT_EQ(field_of(20000, 200, 10.0, {-1e6, 1e6, -6.28}), "");
  EXPECT_EQ(field_of(100, 1, 0.05, {}), "");  // A corridor at the ratio limit.
}

TEST(MapLimitsTest, NamesTheImplausibleFieldAndTheAcceptedRange) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_of(10, 10, 1e-300, {}), "resolution");
  EXPECT_EQ(field_of(10, 10, 5e-324, {}), "resolution");
  EXPECT_EQ(field_of(10, 10, 1e300, {}), "resolution");
  EXPECT_EQ(field_of(10, 10, -0.05, {}), "resolution");
  EXPECT_EQ(field_of(10, 10, nan, {}), "resolution");
  EXPECT_EQ(field_of(10, 10, 0.05, {1e300, 0.0, 0.0}), "origin.x");
  EXPECT_EQ(field_of(10, 10, 0.05, {0.0, -inf, 0.0}), "origin.y");
  EXPECT_EQ(field_of(10, 10, 0.05, {0.0, 0.0, 1e10}), "origin.theta");
  EXPECT_EQ(field_of(0, 10, 0.05, {}), "width");
  EXPECT_EQ(field_of(10, 20001, 0.05, {}), "height");
  EXPECT_EQ(field_of(20000, 1, 0.05, {}), "height");  // The shorter side of a strip.
  EXPECT_EQ(field_of(101, 1, 0.05, {}), "height");
  EXPECT_EQ(field_of(10000, 10000, 0.05, {}), "width");  // 1e8 cells.
  const auto v = check_map_limits(10, 10, 1e-300, {});
  ASSERT_TRUE(v);
  EXPECT_EQ(v->message, "resolution 1e-300 is outside the accepted [0.001, 10] m per cell");
}

TEST(MapLimitsTest, LimitsAreOptions) {
  MapLimits strict;
  strict.max_resolution_m = 0.1;
  strict.max_aspect_ratio = 2;
  EXPECT_TRUE(check_map_limits(10, 10, 0.2, {}, strict));
  EXPECT_TRUE(check_map_limits(30, 10, 0.05, {}, strict));
  EXPECT_FALSE(check_map_limits(20, 10, 0.05, {}, strict));
}

}  // namespace
}  // namespace vlpg
