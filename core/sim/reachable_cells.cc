#include "core/sim/reachable_cells.h"

#include <deque>
#include <opencv2/imgproc.hpp>

namespace vlpg {

std::vector<std::uint8_t> reachable_cells(const OccupancyGrid& map, const Pose2& start,
                                          double radius_m) {
  const int w = map.width();
  const int h = map.height();
  cv::Mat free_cells(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) free_cells.at<std::uint8_t>(y, x) = map.is_free({x, y}) ? 255 : 0;
  }
  // Distance (cells) from each free cell to the nearest cell that is not free.
  cv::Mat clearance;
  cv::distanceTransform(free_cells, clearance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double min_cells = radius_m / map.resolution();
  std::vector<std::uint8_t> reached(static_cast<std::size_t>(w) * h, 0);
  const auto passable = [&](CellIndex c) {
    return map.in_bounds(c) && clearance.at<float>(c.y, c.x) > min_cells;
  };
  const std::optional<CellIndex> first = map.world_to_cell(start.translation());
  if (!first || !passable(*first)) return reached;
  std::deque<CellIndex> queue = {*first};
  reached[static_cast<std::size_t>(map.linear_index(*first))] = 1;
  while (!queue.empty()) {
    const CellIndex c = queue.front();
    queue.pop_front();
    for (const CellIndex n : {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y},
                              CellIndex{c.x, c.y + 1}, CellIndex{c.x, c.y - 1}}) {
      if (!passable(n) || reached[static_cast<std::size_t>(map.linear_index(n))]) continue;
      reached[static_cast<std::size_t>(map.linear_index(n))] = 1;
      queue.push_back(n);
    }
  }
  return reached;
}

}  // namespace vlpg
