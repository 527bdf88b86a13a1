#include "core/eval/map_canvas.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

constexpr std::uint8_t kFreeGrey = 240;
constexpr std::uint8_t kOccupiedGrey = 60;
constexpr std::uint8_t kUnknownGrey = 175;

std::uint8_t grey_of(std::int8_t value) {
  if (value < 0) return kUnknownGrey;
  return value >= OccupancyGrid::kOccupiedThreshold ? kOccupiedGrey : kFreeGrey;
}

}  // namespace

MapCanvas::MapCanvas(const OccupancyGrid& map, cv::Rect cells, double pixels_per_cell)
    : map_(map),
      cells_(cells & cv::Rect(0, 0, map.width(), map.height())),
      pixels_per_cell_(pixels_per_cell) {
  if (cells_.empty()) throw std::invalid_argument("MapCanvas: the cell box is empty");
  if (!(pixels_per_cell > 0.0) || !std::isfinite(pixels_per_cell)) {
    throw std::invalid_argument("MapCanvas: pixels_per_cell must be positive, got " +
                                std::to_string(pixels_per_cell));
  }
  cv::Mat grey(cells_.height, cells_.width, CV_8UC1);
  for (int r = 0; r < cells_.height; ++r) {
    const int y = cells_.y + cells_.height - 1 - r;  // Image row 0 is the top (largest y).
    for (int c = 0; c < cells_.width; ++c) {
      grey.at<std::uint8_t>(r, c) = grey_of(map.value({cells_.x + c, y}));
    }
  }
  const int width = std::max(1, static_cast<int>(std::lround(cells_.width * pixels_per_cell)));
  const int height = std::max(1, static_cast<int>(std::lround(cells_.height * pixels_per_cell)));
  cv::Mat scaled;
  cv::resize(grey, scaled, cv::Size(width, height), 0.0, 0.0, cv::INTER_NEAREST);
  cv::cvtColor(scaled, image_, cv::COLOR_GRAY2BGR);
}

cv::Rect MapCanvas::known_cells(const OccupancyGrid& map, int margin_cells) {
  int x0 = map.width(), y0 = map.height(), x1 = -1, y1 = -1;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.is_unknown({x, y})) continue;
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return {0, 0, map.width(), map.height()};
  const cv::Rect box(x0 - margin_cells, y0 - margin_cells, x1 - x0 + 1 + 2 * margin_cells,
                     y1 - y0 + 1 + 2 * margin_cells);
  return box & cv::Rect(0, 0, map.width(), map.height());
}

cv::Point2d MapCanvas::to_pixel(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d g = map_.world_to_grid(p);
  return {(g.x() - cells_.x) * pixels_per_cell_,
          (cells_.y + cells_.height - g.y()) * pixels_per_cell_};
}

cv::Point MapCanvas::to_pixel_int(const Eigen::Vector2d& p) const {
  const cv::Point2d q = to_pixel(p);
  return {static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y))};
}

cv::Rect MapCanvas::cell_rect(CellIndex c) const {
  const auto edge = [&](double cells) {
    return static_cast<int>(std::lround(cells * pixels_per_cell_));
  };
  const int left = edge(c.x - cells_.x);
  const int top = edge(cells_.y + cells_.height - 1 - c.y);
  return {left, top, std::max(1, edge(c.x - cells_.x + 1) - left),
          std::max(1, edge(cells_.y + cells_.height - c.y) - top)};
}

void MapCanvas::blend(const cv::Mat& layer, const cv::Mat& layer_mask, double alpha) {
  cv::Mat mixed;
  cv::addWeighted(layer, alpha, image_, 1.0 - alpha, 0.0, mixed);
  mixed.copyTo(image_, layer_mask);
}

}  // namespace vlpg
