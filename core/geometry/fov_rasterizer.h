#ifndef VLPG_CORE_GEOMETRY_FOV_RASTERIZER_H_
#define VLPG_CORE_GEOMETRY_FOV_RASTERIZER_H_

#include <cstdint>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"

namespace vlpg {

struct FovOptions {
  double hfov_rad = kPi / 2.0;  // Horizontal field of view, rad, in (0, pi); 90 deg, as every FOV.
  double max_range_m = 4.0;     // Cells whose centre is farther are not seen, m, > 0.
  bool unknown_blocks = true;   // Unknown cells stop rays like occupied ones (and are seen).

  // Throws std::invalid_argument naming the first field that is out of its range.
  void validate() const;
};

// Rasterizes camera field-of-view sectors on one grid. A cell is seen when its centre is within
// 'max_range_m' and +-hfov/2 of the optical axis and the segment from the camera to its centre
// crosses no blocking cell (occupied, or unknown when 'unknown_blocks') before it, touching one
// at a corner counting as crossing it: the first blocking cell is seen, the cells behind it are
// not. Computed exactly, without rays, by shadow casting: per 90-degree quadrant around the
// camera, columns are swept outward and each run of blocking cells shadows the slopes it spans in
// the columns behind it, so the cost follows the lit cells and blocking runs. Holds blocking masks
// of the grid (two bytes per cell) and scratch buffers, so repeated calls allocate nothing: not
// thread-safe, use one per thread.
class FovRasterizer {
 public:
  // Keeps a reference to 'grid', which must outlive this and keep its size. Throws
  // std::invalid_argument if 'options' does not validate.
  FovRasterizer(const OccupancyGrid& grid, FovOptions options);
  FovRasterizer(OccupancyGrid&& grid, FovOptions options) = delete;

  const FovOptions& options() const { return options_; }
  // How many rays a ray caster would need to keep neighbours less than half a cell apart at max
  // range. The sweep casts none (it is exact); kept as the sector's angular size in cells.
  int ray_count() const { return ray_count_; }

  // Clears 'out' and appends the linear indices of the cells seen from 'camera_pose' (world
  // frame, theta along the optical axis), each once, in no particular order. A camera outside
  // the grid or in a blocking cell sees nothing. Throws std::invalid_argument if 'camera_pose'
  // is not finite.
  void rasterize(const Pose2& camera_pose, std::vector<std::int32_t>& out);
  std::vector<std::int32_t> rasterize(const Pose2& camera_pose);

 private:
  // An open interval of slopes (minor over major offset from the camera) within a quadrant.
  struct SlopeRange {
    double lo;
    double hi;
  };
  class Sweep;  // One call's sweep, defined with the algorithm.

  const OccupancyGrid* grid_;
  FovOptions options_;
  double range_cells_;
  int ray_count_;
  // 1 where a cell blocks, stored twice so that a sweep along either axis reads memory in order:
  // by row (index y * width + x) and by column (index x * height + y).
  std::vector<std::uint8_t> blocking_by_row_;
  std::vector<std::uint8_t> blocking_by_column_;
  std::vector<std::int32_t> found_;   // Sweep output, sized for the largest sector.
  std::vector<SlopeRange> lit_;       // Sweep scratch: slopes not yet shadowed.
  std::vector<SlopeRange> next_lit_;  // Sweep scratch: 'lit_' minus the current shadows.
  std::vector<SlopeRange> shadows_;   // Sweep scratch: slopes blocked by the current column.
};

}  // namespace vlpg

#endif  // VLPG_CORE_GEOMETRY_FOV_RASTERIZER_H_
