#ifndef VLPG_CORE_EVAL_MAP_CANVAS_H_
#define VLPG_CORE_EVAL_MAP_CANVAS_H_

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/map/occupancy_grid.h"

namespace vlpg {

// A BGR image of an occupancy map at a fixed scale, for evaluation figures: free cells light,
// occupied dark, unknown mid grey, north up. Maps world points (through the grid's origin,
// yaw included) to pixel coordinates, so anything in the map frame can be drawn on it. Keeps a
// reference to the map, which must outlive the canvas.
class MapCanvas {
 public:
  // Draws the cells of 'map' within the cell box [x0, x1) x [y0, y1) (clamped to the grid) at
  // 'pixels_per_cell' (> 0); throws std::invalid_argument on an empty box or bad scale.
  MapCanvas(const OccupancyGrid& map, cv::Rect cells, double pixels_per_cell);

  // The smallest cell box holding every known cell of 'map', grown by 'margin_cells' (whole
  // map when nothing is known).
  static cv::Rect known_cells(const OccupancyGrid& map, int margin_cells);

  cv::Mat& image() { return image_; }
  const cv::Mat& image() const { return image_; }
  double pixels_per_cell() const { return pixels_per_cell_; }
  double pixels_per_meter() const { return pixels_per_cell_ / map_.resolution(); }

  // The sub-pixel image position of the world point 'p' (map frame, metres).
  cv::Point2d to_pixel(const Eigen::Vector2d& p) const;
  // As above, rounded to the nearest pixel.
  cv::Point to_pixel_int(const Eigen::Vector2d& p) const;
  // The image rectangle covered by grid cell 'c' (any cell, in bounds or not).
  cv::Rect cell_rect(CellIndex c) const;

  // Blends 'layer' (BGR, image size) into the pixels where 'layer_mask' (CV_8U, image size) is
  // nonzero, with weight 'alpha' in [0, 1] for the layer.
  void blend(const cv::Mat& layer, const cv::Mat& layer_mask, double alpha);

 private:
  const OccupancyGrid& map_;
  cv::Rect cells_;
  double pixels_per_cell_;
  cv::Mat image_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_MAP_CANVAS_H_
