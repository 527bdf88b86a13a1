#include "core/eval/map_canvas.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vlpg {
namespace {

// 20 x 10 cells of 0.1 m from (-1, -1): unknown except a free block with one occupied cell.
OccupancyGrid grid() {
  OccupancyGrid g = OccupancyGrid::filled(20, 10, 0.1, {-1.0, -1.0, 0.0}, OccupancyGrid::kUnknown);
  for (int y = 2; y < 6; ++y) {
    for (int x = 4; x < 12; ++x) g.set_value({x, y}, OccupancyGrid::kFree);
  }
  g.set_value({5, 3}, OccupancyGrid::kOccupied);
  return g;
}

TEST(MapCanvasTest, DrawsWholeGridNorthUp) {
  const OccupancyGrid g = grid();
  const MapCanvas canvas(g, cv::Rect(0, 0, 20, 10), 4.0);
  ASSERT_EQ(canvas.image().cols, 80);
  ASSERT_EQ(canvas.image().rows, 40);
  EXPECT_DOUBLE_EQ(canvas.pixels_per_meter(), 40.0);
  // Cell (5, 3) is image rows (10 - 1 - 3) * 4 = 24..27, columns 20..23.
  const cv::Vec3b occupied = canvas.image().at<cv::Vec3b>(25, 21);
  const cv::Vec3b free = canvas.image().at<cv::Vec3b>(25, 29);
  const cv::Vec3b unknown = canvas.image().at<cv::Vec3b>(1, 1);
  EXPECT_LT(occupied[0], unknown[0]);
  EXPECT_LT(unknown[0], free[0]);
  EXPECT_EQ(canvas.cell_rect({5, 3}), cv::Rect(20, 24, 4, 4));
  // The world point at the grid origin is the image's lower-left corner.
  const cv::Point2d p = canvas.to_pixel({-1.0, -1.0});
  EXPECT_NEAR(p.x, 0.0, 1e-9);
  EXPECT_NEAR(p.y, 40.0, 1e-9);
  EXPECT_EQ(canvas.to_pixel_int({-0.45, -0.65}), cv::Point(22, 26));  // Centre of cell (5, 3).
}

TEST(MapCanvasTest, CropsToKnownCells) {
  const OccupancyGrid g = grid();
  EXPECT_EQ(MapCanvas::known_cells(g, 0), cv::Rect(4, 2, 8, 4));
  EXPECT_EQ(MapCanvas::known_cells(g, 1), cv::Rect(3, 1, 10, 6));
  EXPECT_EQ(MapCanvas::known_cells(g, 50), cv::Rect(0, 0, 20, 10));
  const MapCanvas canvas(g, MapCanvas::known_cells(g, 0), 2.0);
  EXPECT_EQ(canvas.image().size(), cv::Size(16, 8));
  EXPECT_EQ(canvas.cell_rect({5, 3}), cv::Rect(2, 4, 2, 2));
}

TEST(MapCanvasTest, RejectsEmptyBoxAndBadScale) {
  const OccupancyGrid g = grid();
  EXPECT_THROW(MapCanvas(g, cv::Rect(30, 30, 5, 5), 2.0), std::invalid_argument);
  EXPECT_THROW(MapCanvas(g, cv::Rect(0, 0, 5, 5), 0.0), std::invalid_argument);
}

TEST(MapCanvasTest, BlendsOnlyMaskedPixels) {
  const OccupancyGrid g = grid();
  MapCanvas canvas(g, cv::Rect(0, 0, 20, 10), 1.0);
  const cv::Mat layer(canvas.image().size(), CV_8UC3, cv::Scalar(0, 0, 255));
  cv::Mat mask(canvas.image().size(), CV_8UC1, cv::Scalar(0));
  mask.at<std::uint8_t>(0, 0) = 255;
  const cv::Vec3b before = canvas.image().at<cv::Vec3b>(0, 1);
  canvas.blend(layer, mask, 1.0);
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(0, 1), before);
}

}  // namespace
}  // namespace vlpg
