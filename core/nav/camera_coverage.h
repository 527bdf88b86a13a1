#ifndef VLPG_CORE_NAV_CAMERA_COVERAGE_H_
#define VLPG_CORE_NAV_CAMERA_COVERAGE_H_

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/fov_rasterizer.h"
#include "core/geometry/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/planning/costmap.h"

namespace vlpg {

// What the camera must have seen before exploration ends (issue 18: a 4 m range sensor maps a
// room through its door, its frontiers vanish, and the camera never looks in).
struct CameraCoverageOptions {
  bool enabled = true;           // Explore until the camera saw the free cells, not just the map.
  double range_m = 3.0;          // A cell counts as seen within this range of the camera, m, > 0.
  double hfov_rad = kPi / 2.0;   // The camera's field of view, rad, in (0, pi).
  double min_target_m2 = 0.25;   // Smaller unseen patches are not worth a trip, m^2, > 0.
  double view_distance_m = 2.5;  // Viewpoints stand at most this far from what they look at, m.
  double min_view_distance_m = 0.5;  // ... and at least this far, m, >= 0.
  // Viewpoints keep this clearance from obstacles (one at a door frame stalls the follower), m.
  double viewpoint_clearance_m = 0.35;
  double heading_tolerance_rad = 0.3;  // A viewpoint is reached facing its target this well, rad.
  // Theta*'s lethal radius for viewpoints is the robot's plus this, m, >= 0. Three of the local
  // planner's pose sigmas (0.05 m): with the missions' 0.1 m Theta* led through 0.6 m gaps
  // between a bar stool and a chair where the follower's collision risk held the robot still,
  // and the nursery's viewpoint was given up (issue 18).
  double planning_margin_m = 0.15;
  double map_refresh_s = 1.0;  // The raycast map follows the robot's at most this often, s, >= 0.

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// The cells of the robot's map the camera has seen within range_m, its field of view clipped by
// a raycast on that map (occupied and unknown cells block), and the cells given up on.
class CameraCoverage {
 public:
  explicit CameraCoverage(const CameraCoverageOptions& options);

  // Marks the free cells of 'map' (version 'map_version') seen from 'camera_pose' at robot time
  // 'now_s'. A map of another size or origin starts the coverage over (counted in resets()).
  void mark(const OccupancyGrid& map, std::uint64_t map_version, const Pose2& camera_pose,
            double now_s);
  // Marks 'cells' (linear indices) as given up: no longer targets.
  void give_up(std::span<const std::int32_t> cells);

  bool seen(std::int32_t i) const { return state(i) == kSeen; }
  bool given_up(std::int32_t i) const { return state(i) == kGivenUp; }
  int resets() const { return resets_; }
  const CameraCoverageOptions& options() const { return options_; }

 private:
  static constexpr std::uint8_t kUnseen = 0;
  static constexpr std::uint8_t kSeen = 1;
  static constexpr std::uint8_t kGivenUp = 2;
  std::uint8_t state(std::int32_t i) const {
    return i >= 0 && static_cast<std::size_t>(i) < state_.size()
               ? state_[static_cast<std::size_t>(i)]
               : kUnseen;
  }

  CameraCoverageOptions options_;
  std::unique_ptr<OccupancyGrid> map_;  // The rasterizer's copy; on the heap, it keeps a pointer.
  std::optional<FovRasterizer> rasterizer_;
  std::uint64_t map_version_ = 0;
  double map_time_s_ = 0.0;
  std::vector<std::uint8_t> state_;
  std::vector<std::int32_t> lit_;
  int resets_ = 0;
};

// An unseen patch of free cells and where to look at it from.
struct CoverageTarget {
  std::vector<std::int32_t> cells;                // Linear indices into the robot's map.
  Eigen::Vector2d aim = Eigen::Vector2d::Zero();  // The patch's cell nearest its centroid.
  std::optional<Pose2> viewpoint;  // Facing 'aim'; nullopt when no reachable cell sees it.
  double path_m = 0.0;             // Path length from the robot to the viewpoint, m.
};

// The 8-connected patches of free cells of 'map' neither seen nor given up in 'coverage', of
// at least min_target_m2, each with the nearest (by 'distances', from reachable_distances on
// 'costmap', built from 'map') reachable viewpoint with viewpoint_clearance_m within
// [min_view_distance_m, view_distance_m] of its aim and a clear line of sight to it; nearest first,
// those without a viewpoint last.
std::vector<CoverageTarget> coverage_targets(const OccupancyGrid& map, const Costmap& costmap,
                                             std::span<const float> distances,
                                             const CameraCoverage& coverage);

// Free cells of 'map' 8-connected through free cells to 'start' (linear indices): the free
// space the robot could ever see, the denominator of the seen fraction.
std::vector<std::int32_t> connected_free_cells(const OccupancyGrid& map, CellIndex start);

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_CAMERA_COVERAGE_H_
