#include "core/eval/object_class.h"

#include <gtest/gtest.h>

#include "core/sim/world_rasterizer.h"

namespace vlpg {
namespace {

WorldObject object(double w, double d, double z_min) {
  WorldObject o;
  o.footprint = box_footprint({1.0, 1.0, 0.3}, w, d);
  o.z_min = z_min;
  o.z_max = z_min + 0.2;
  return o;
}

TEST(ObjectClassTest, SizeIsTheLongestFootprintSide) {
  EXPECT_EQ(size_class(object(0.2, 0.45, 0.0)), SizeClass::kSmall);
  EXPECT_EQ(size_class(object(0.55, 0.3, 0.0)), SizeClass::kMedium);
  EXPECT_EQ(size_class(object(0.6, 1.2, 0.0)), SizeClass::kLarge);
  EXPECT_EQ(size_class(WorldObject{}), SizeClass::kSmall);  // No footprint.
}

TEST(ObjectClassTest, HeightIsWhereTheObjectStarts) {
  EXPECT_EQ(height_class(object(0.3, 0.3, 0.0)), HeightClass::kFloor);
  EXPECT_EQ(height_class(object(0.3, 0.3, 0.75)), HeightClass::kRaised);
  EXPECT_EQ(height_class(object(0.3, 0.3, 1.2)), HeightClass::kHigh);
  EXPECT_EQ(to_string(HeightClass::kRaised), "raised");
  EXPECT_EQ(to_string(SizeClass::kLarge), "large");
}

}  // namespace
}  // namespace vlpg
