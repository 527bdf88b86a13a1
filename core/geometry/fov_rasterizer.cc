#include "core/geometry/fov_rasterizer.h"

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/options/option_checks.h"

namespace vlpg {
namespace {

template <bool kUnknownBlocks>
bool is_blocking(std::int8_t value) {
  if constexpr (kUnknownBlocks) {
    // -1 becomes 255: one comparison catches unknown and occupied.
    return static_cast<std::uint8_t>(value) >= OccupancyGrid::kOccupiedThreshold;
  } else {
    return value >= OccupancyGrid::kOccupiedThreshold;
  }
}

// Widens the FOV's slope bounds in each quadrant: they only limit the cells looked at, the exact
// bearing test decides, so rounding in tan() must not drop a cell that test accepts.
constexpr double kSlopeSlack = 1e-9;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The four quadrants around the camera, named after the grid axis at their middle.
enum class Quadrant { kEast, kNorth, kWest, kSouth };

// Returns whether quadrant 'kQuadrant' owns the offset ('dx', 'dy') from the camera: the quadrant
// whose axis is nearest, each diagonal going to the quadrant that ends there counter-clockwise, so
// that every non-zero offset has exactly one owner.
template <Quadrant kQuadrant>
bool owns(double dx, double dy) {
  if constexpr (kQuadrant == Quadrant::kEast) return dx > 0.0 && -dx < dy && dy <= dx;
  if constexpr (kQuadrant == Quadrant::kNorth) return dy > 0.0 && -dy <= dx && dx < dy;
  if constexpr (kQuadrant == Quadrant::kWest) return dx < 0.0 && dx <= dy && dy < -dx;
  if constexpr (kQuadrant == Quadrant::kSouth) return dy < 0.0 && dy < dx && dx <= -dy;
}

constexpr bool is_along_x(Quadrant q) { return q == Quadrant::kEast || q == Quadrant::kWest; }
constexpr bool is_mirrored(Quadrant q) { return q == Quadrant::kWest || q == Quadrant::kSouth; }

// A quadrant seen in its own frame: the major axis points from the camera through the quadrant's
// middle, the minor axis is the other grid axis, unmirrored. Frame cell (i, j) spans
// [i, i + 1] x [j, j + 1] in frame cell units, has the linear index
// base + i * major_stride + j * minor_stride and its blocking flag at
// mask[mask_base + i * mask_stride + j].
struct QuadrantFrame {
  int major_size;
  int minor_size;
  std::int32_t base;
  std::int32_t major_stride;
  std::int32_t minor_stride;
  const std::uint8_t* mask;
  std::int32_t mask_base;
  std::int32_t mask_stride;
  double camera_major;
  double camera_minor;
  double axis_major;
  double axis_minor;
};

// 'by_row' and 'by_column' are blocking flags indexed y * width + x and x * height + y;
// 'camera' and 'axis' are in the grid frame.
QuadrantFrame make_frame(Quadrant q, const OccupancyGrid& grid, const std::uint8_t* by_row,
                         const std::uint8_t* by_column, const Eigen::Vector2d& camera,
                         const Eigen::Vector2d& axis) {
  const bool along_x = is_along_x(q);
  const int sign = is_mirrored(q) ? -1 : 1;
  QuadrantFrame f;
  f.major_size = along_x ? grid.width() : grid.height();
  f.minor_size = along_x ? grid.height() : grid.width();
  const std::int32_t major_step = along_x ? 1 : grid.width();  // Index step of one cell.
  f.base = sign < 0 ? (f.major_size - 1) * major_step : 0;
  f.major_stride = sign * major_step;
  f.minor_stride = along_x ? grid.width() : 1;
  f.mask = along_x ? by_column : by_row;
  f.mask_base = sign < 0 ? (f.major_size - 1) * f.minor_size : 0;
  f.mask_stride = sign * f.minor_size;
  const double camera_major = along_x ? camera.x() : camera.y();
  f.camera_major = sign < 0 ? f.major_size - camera_major : camera_major;
  f.camera_minor = along_x ? camera.y() : camera.x();
  f.axis_major = sign * (along_x ? axis.x() : axis.y());
  f.axis_minor = along_x ? axis.y() : axis.x();
  return f;
}

// Returns the grid cell of frame cell ('i', 'j') of quadrant 'kQuadrant'.
template <Quadrant kQuadrant>
CellIndex grid_cell(const QuadrantFrame& f, int i, int j) {
  const int major = is_mirrored(kQuadrant) ? f.major_size - 1 - i : i;
  return is_along_x(kQuadrant) ? CellIndex{major, j} : CellIndex{j, major};
}

// floor() and ceil() of values well inside the int range, without the library call they are
// without SSE4.1.
int floor_int(double v) {
  const int truncated = static_cast<int>(v);
  return v < truncated ? truncated - 1 : truncated;
}
int ceil_int(double v) {
  const int truncated = static_cast<int>(v);
  return v > truncated ? truncated + 1 : truncated;
}

// Blocking masks are padded by this many zero bytes so that a word can be read at any cell.
constexpr std::size_t kMaskPadding = sizeof(std::uint64_t);

// Returns the first j in ['from', 'last'] with mask[j] != 'flag' (mask bytes are 0 or 1), or
// 'last' + 1, reading eight flags at a time: up to seven bytes past 'last', hence the padding.
int next_flag(const std::uint8_t* mask, int from, int last, std::uint8_t flag) {
  static_assert(std::endian::native == std::endian::little, "the first flag is the lowest byte");
  const std::uint64_t differ = flag == 0 ? 0 : 0x0101010101010101u;
  for (int j = from; j <= last; j += 8) {
    std::uint64_t word = 0;
    std::memcpy(&word, mask + j, sizeof(word));
    word ^= differ;
    if (word != 0) return std::min(j + std::countr_zero(word) / 8, last + 1);
  }
  return last + 1;
}

// Returns 1 where a cell of 'grid' blocks, else 0, indexed y * width + x or, if 'by_column',
// x * height + y, and followed by kMaskPadding zeros.
std::vector<std::uint8_t> blocking_mask(const OccupancyGrid& grid, bool unknown_blocks,
                                        bool by_column) {
  const std::size_t w = static_cast<std::size_t>(grid.width());
  const std::size_t h = static_cast<std::size_t>(grid.height());
  std::vector<std::uint8_t> mask(w * h + kMaskPadding, 0);
  for (std::size_t y = 0; y < h; ++y) {
    for (std::size_t x = 0; x < w; ++x) {
      const std::int8_t value = grid.data()[y * w + x];
      mask[by_column ? x * h + y : y * w + x] =
          unknown_blocks ? is_blocking<true>(value) : is_blocking<false>(value);
    }
  }
  return mask;
}

}  // namespace

// One call's shadow-casting sweep. In a quadrant's frame, the segment from the camera to the
// centre of a cell in column i (major extent [i, i + 1]) crosses every column before i completely
// and stays inside its own cell within column i (its slope is at most 1). So the cell is occluded
// exactly when its centre's slope lies in the slope span of a blocking cell of an earlier column:
// the sweep keeps the still lit slopes as sorted open ranges, outputs the lit cells of a column,
// then removes the closed spans of the column's runs of blocking cells.
class FovRasterizer::Sweep {
 public:
  Sweep(FovRasterizer& rasterizer, const Eigen::Vector2d& camera, const Eigen::Vector2d& axis)
      : r_(rasterizer),
        camera_(camera),
        axis_(axis),
        range_sq_(r_.range_cells_ * r_.range_cells_),
        cos_half_fov_sq_(std::pow(std::cos(0.5 * r_.options_.hfov_rad), 2)) {}

  // Writes the cells seen to the front of 'found_' and returns how many there are.
  std::size_t run(CellIndex camera_cell) {
    // The camera's cell belongs to no quadrant when the camera sits at its centre.
    if (camera_cell.x + 0.5 - camera_.x() == 0.0 && camera_cell.y + 0.5 - camera_.y() == 0.0) {
      r_.found_[found_++] = r_.grid_->linear_index(camera_cell);
    }
    const OccupancyGrid& grid = *r_.grid_;
    const std::uint8_t* by_row = r_.blocking_by_row_.data();
    const std::uint8_t* by_column = r_.blocking_by_column_.data();
    sweep_quadrant<Quadrant::kEast>(
        make_frame(Quadrant::kEast, grid, by_row, by_column, camera_, axis_));
    sweep_quadrant<Quadrant::kNorth>(
        make_frame(Quadrant::kNorth, grid, by_row, by_column, camera_, axis_));
    sweep_quadrant<Quadrant::kWest>(
        make_frame(Quadrant::kWest, grid, by_row, by_column, camera_, axis_));
    sweep_quadrant<Quadrant::kSouth>(
        make_frame(Quadrant::kSouth, grid, by_row, by_column, camera_, axis_));
    return found_;
  }

 private:
  // Whether the centre of grid cell 'c' is in range and bearing and in 'kQuadrant'.
  template <Quadrant kQuadrant>
  bool is_target(CellIndex c) const {
    const double dx = c.x + 0.5 - camera_.x();
    const double dy = c.y + 0.5 - camera_.y();
    const double dist_sq = dx * dx + dy * dy;
    const double along = dx * axis_.x() + dy * axis_.y();
    return dist_sq <= range_sq_ && along >= 0.0 && along * along >= cos_half_fov_sq_ * dist_sq &&
           owns<kQuadrant>(dx, dy);
  }

  template <Quadrant kQuadrant>
  void sweep_quadrant(const QuadrantFrame& f) {
    const double axis_angle = std::atan2(f.axis_minor, f.axis_major);
    const double half_fov = 0.5 * r_.options_.hfov_rad;
    const double first = std::max(axis_angle - half_fov, -kPi / 4.0);
    const double last = std::min(axis_angle + half_fov, kPi / 4.0);
    if (first > last) return;
    fov_lo_ = std::tan(first) - kSlopeSlack;
    fov_hi_ = std::tan(last) + kSlopeSlack;
    r_.lit_.assign(1, {fov_lo_, fov_hi_});
    const int i_first = std::max(0, floor_int(f.camera_major));
    const int i_last = floor_int(std::min(f.major_size - 1.0, f.camera_major + r_.range_cells_));
    for (int i = i_first; i <= i_last && !r_.lit_.empty(); ++i) {
      const double near_edge = i - f.camera_major;  // Major extent of the column, from the camera.
      if (near_edge + 0.5 > 0.0) output_lit_cells<kQuadrant>(f, i, near_edge + 0.5);
      collect_shadows(f, i, near_edge);
      remove_shadows();
    }
  }

  // Appends the cells of column 'i' (centres at major offset 'centre' > 0) that are targets and
  // whose centre slope is lit. The targets of a column are contiguous (a disc, a cone and the
  // quadrant are convex), so the exact test runs only to find their ends.
  template <Quadrant kQuadrant>
  void output_lit_cells(const QuadrantFrame& f, int i, double centre) {
    const double chord = std::sqrt(std::max(0.0, range_sq_ - centre * centre));
    const double to_j = f.camera_minor - 0.5;  // A centre at minor offset v is in cell v + to_j.
    int lo = std::max(0, floor_int(std::max(fov_lo_ * centre, -chord) + to_j));
    int hi = std::min(f.minor_size - 1, floor_int(std::min(fov_hi_ * centre, chord) + to_j) + 1);
    const auto target = [&](int j) { return is_target<kQuadrant>(grid_cell<kQuadrant>(f, i, j)); };
    while (lo <= hi && !target(lo)) ++lo;
    while (hi >= lo && !target(hi)) --hi;
    if (lo > hi) return;
    const std::int32_t column = f.base + i * f.major_stride;
    for (const SlopeRange& range : r_.lit_) {
      const int from = std::max(lo, floor_int(range.lo * centre + to_j) + 1);
      const int to = std::min(hi, ceil_int(range.hi * centre + to_j) - 1);
      if (from > to) continue;
      const auto count = static_cast<std::size_t>(to - from) + 1;
      if (found_ + count > r_.found_.size()) r_.found_.resize(2 * (found_ + count));
      std::int32_t* cell = r_.found_.data() + found_;
      for (int j = from; j <= to; ++j) *cell++ = column + j * f.minor_stride;
      found_ += count;
    }
  }

  // Collects in 'shadows_', sorted and merged, the slope spans of the runs of blocking cells of
  // column 'i' (major extent from 'near_edge' to 'near_edge' + 1) that reach a lit slope.
  void collect_shadows(const QuadrantFrame& f, int i, double near_edge) {
    const double near = std::max(near_edge, 0.0);  // The camera's column starts at the camera.
    const double far = near_edge + 1.0;
    const double inv_near = near_edge > 0.0 ? 1.0 / near_edge : 0.0;
    const double inv_far = 1.0 / far;
    const double chord = std::sqrt(std::max(0.0, range_sq_ - near * near));
    // Slopes of the bottom and top edges' extreme corners at minor offsets 'b' and 't'; in the
    // camera's column the cells reach the camera's major position, where they run to infinity.
    const auto bottom_slope = [&](double b) {
      if (b >= 0.0) return b * inv_far;
      return near_edge > 0.0 ? b * inv_near : -kInfinity;
    };
    const auto top_slope = [&](double t) {
      if (t <= 0.0) return t * inv_far;
      return near_edge > 0.0 ? t * inv_near : kInfinity;
    };
    const std::uint8_t* mask =
        f.mask + f.mask_base + static_cast<std::ptrdiff_t>(i) * f.mask_stride;
    std::vector<SlopeRange>& shadows = r_.shadows_;
    shadows.clear();
    int j_done = -1;
    for (const SlopeRange& range : r_.lit_) {
      const double v_lo = std::max(range.lo < 0.0 ? range.lo * far : range.lo * near, -chord);
      const double v_hi = std::min(range.hi > 0.0 ? range.hi * far : range.hi * near, chord);
      const int j_lo = std::max(std::max(j_done + 1, 0), floor_int(f.camera_minor + v_lo));
      const int j_hi = std::min(f.minor_size - 1, floor_int(f.camera_minor + v_hi));
      for (int j = next_flag(mask, j_lo, j_hi, 0); j <= j_hi; j = next_flag(mask, j, j_hi, 0)) {
        const int run_last = next_flag(mask, j, j_hi, 1) - 1;
        const double lo = bottom_slope(j - f.camera_minor);
        const double hi = top_slope(run_last + 1 - f.camera_minor);
        if (!shadows.empty() && lo <= shadows.back().hi) {
          shadows.back().hi = std::max(shadows.back().hi, hi);
        } else {
          shadows.push_back({lo, hi});
        }
        j = run_last + 1;
      }
      j_done = std::max(j_done, j_hi);
    }
  }

  // Removes the closed spans 'shadows_' from the open ranges 'lit_'.
  void remove_shadows() {
    const std::vector<SlopeRange>& shadows = r_.shadows_;
    if (shadows.empty()) return;
    std::vector<SlopeRange>& next = r_.next_lit_;
    next.clear();
    std::size_t s = 0;
    for (const SlopeRange& range : r_.lit_) {
      double from = range.lo;
      while (s < shadows.size() && shadows[s].hi <= from) ++s;
      for (std::size_t t = s; t < shadows.size() && shadows[t].lo < range.hi && from < range.hi;
           ++t) {
        if (shadows[t].lo > from) next.push_back({from, shadows[t].lo});
        from = std::max(from, shadows[t].hi);
      }
      if (from < range.hi) next.push_back({from, range.hi});
    }
    r_.lit_.swap(next);
  }

  FovRasterizer& r_;
  Eigen::Vector2d camera_;  // Grid frame, cells.
  Eigen::Vector2d axis_;    // Unit optical axis, grid frame.
  double range_sq_;
  double cos_half_fov_sq_;
  double fov_lo_ = 0.0;  // The current quadrant's slopes of the FOV, widened by kSlopeSlack.
  double fov_hi_ = 0.0;
  std::size_t found_ = 0;  // Cells written to 'r_.found_'.
};

void FovOptions::validate() const {
  const OptionChecks checks("FovOptions");
  checks.require(std::isfinite(hfov_rad) && hfov_rad > 0.0 && hfov_rad < kPi, "hfov_rad", hfov_rad,
                 "in (0, pi)");
  checks.positive(max_range_m, "max_range_m");
}

FovRasterizer::FovRasterizer(const OccupancyGrid& grid, FovOptions options)
    : grid_(&grid), options_(options) {
  options_.validate();
  range_cells_ = options_.max_range_m / grid.resolution();
  // n - 1 > 2 * range * hfov intervals keep neighbouring rays < 0.5 cell apart at max range.
  ray_count_ = static_cast<int>(std::min(std::floor(2.0 * range_cells_ * options_.hfov_rad) + 2.0,
                                         double{std::numeric_limits<int>::max()}));
  // Steiner's formula bounds the cells whose centre lies in the sector (area hfov / 2 * r^2,
  // perimeter (2 + hfov) * r) by its area grown by half a cell diagonal; plus the camera's cell.
  const double r = range_cells_;
  const double sector_bound = 0.5 * options_.hfov_rad * r * r +
                              std::sqrt(0.5) * (2.0 + options_.hfov_rad) * r + kPi / 2.0 + 2.0;
  found_.resize(
      static_cast<std::size_t>(std::min(sector_bound, static_cast<double>(grid.data().size()))));
  blocking_by_row_ = blocking_mask(grid, options_.unknown_blocks, false);
  blocking_by_column_ = blocking_mask(grid, options_.unknown_blocks, true);
}

void FovRasterizer::rasterize(const Pose2& camera_pose, std::vector<std::int32_t>& out) {
  out.clear();
  if (!camera_pose.is_finite()) {
    throw std::invalid_argument("FovRasterizer::rasterize: camera_pose is not finite");
  }
  const OccupancyGrid& grid = *grid_;
  const std::optional<CellIndex> cell = grid.world_to_cell(camera_pose.translation());
  if (!cell || blocking_by_row_[grid.linear_index(*cell)] != 0) return;
  const double axis_angle = camera_pose.theta - grid.origin().theta;
  const std::size_t found = Sweep(*this, grid.world_to_grid(camera_pose.translation()),
                                  {std::cos(axis_angle), std::sin(axis_angle)})
                                .run(*cell);
  out.assign(found_.begin(), found_.begin() + static_cast<std::ptrdiff_t>(found));
}

std::vector<std::int32_t> FovRasterizer::rasterize(const Pose2& camera_pose) {
  std::vector<std::int32_t> out;
  rasterize(camera_pose, out);
  return out;
}

}  // namespace vlpg
