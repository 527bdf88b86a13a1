#include "core/perception/detection.h"

#include <gtest/gtest.h>

namespace vlpg {
namespace {

Detection box(int u_min, int u_max) {
  Detection d;
  d.u_min = u_min;
  d.u_max = u_max;
  return d;
}

TEST(DetectionTest, TheBoxCentreLiesBetweenThePixelEdgesOfItsInclusiveBounds) {
  EXPECT_DOUBLE_EQ(box_centre_u(box(0, 0)), 0.5);  // One column: its middle.
  EXPECT_DOUBLE_EQ(box_centre_u(box(10, 19)), 15.0);
  EXPECT_DOUBLE_EQ(box_centre_u(box(0, 639)), 320.0);  // The whole 640-px image.
}

TEST(DetectionTest, PixelErrorIsTheCentresDistanceFromTheMiddleColumnEitherSide) {
  EXPECT_DOUBLE_EQ(pixel_error_px(box(0, 639), 640), 0.0);
  EXPECT_DOUBLE_EQ(pixel_error_px(box(310, 319), 640), 5.0);   // Centre 315.
  EXPECT_DOUBLE_EQ(pixel_error_px(box(320, 339), 640), 10.0);  // Centre 330.
}

}  // namespace
}  // namespace vlpg
