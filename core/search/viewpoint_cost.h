#ifndef VLPG_CORE_SEARCH_VIEWPOINT_COST_H_
#define VLPG_CORE_SEARCH_VIEWPOINT_COST_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/fov_rasterizer.h"
#include "core/geometry/pose2.h"
#include "core/map/distance_field.h"
#include "core/map/occupancy_grid.h"
#include "core/search/probability_map.h"

namespace vlpg {

// How J_quality (paper eq. 11) is computed.
enum class QualityMode {
  // The default (docs/architecture.md, "Choices the paper leaves open"): a fixed fan of rays
  // over the hfov, a fixed number of samples per ray, each adding 1 - p_l; samples past the
  // first blocking cell (which adds its own) or off the window add 1 as unseen, and a camera
  // outside the window sees nothing (1).
  // Normalised by the sample count, in [0, 1]: seeing more likely cells lowers it.
  kRayFan,
  // The paper as written: the sum of 1 - p_l over the visible FOV cells. Minimising it rewards
  // viewpoints that see few cells (an occluded view sums little), which is why it is not default.
  kPaperFovSum,
};

struct ViewpointCostOptions {
  double w_d = 0.1;    // w_d, 1/m^2, >= 0 (paper eq. 9; user-defined there).
  double w_q = 10.0;   // w_q, >= 0 (paper eq. 9): ray-fan J_quality is in [0, 1].
  double w_obs = 1.0;  // w_obs, >= 0 (paper eq. 9).
  QualityMode quality_mode = QualityMode::kRayFan;  // See QualityMode.
  int fan_ray_count = 32;       // kRayFan: rays spread evenly over the hfov, >= 2.
  double fan_step_cells = 1.0;  // kRayFan: spacing of samples along a ray, cells, > 0.

  // Throws std::invalid_argument naming the first field that is out of its range.
  void validate() const;
};

// The viewpoint cost J = w_d J_distance + w_q J_quality + w_obs J_obstacle (paper eqs. 9-12) on
// one local window. J_distance is the squared distance between positions (the identity metric of
// eq. 10 on x, y, m^2); J_obstacle = exp(-d_o^2) with d_o the clearance in metres.
// Not thread-safe (holds a FovRasterizer for kPaperFovSum).
class ViewpointCost {
 public:
  struct Terms {
    double distance = 0.0;  // J_distance, m^2.
    double quality = 0.0;   // J_quality, per 'quality_mode'.
    double obstacle = 0.0;  // J_obstacle, in (0, 1].
    double total = 0.0;     // J.
  };

  // Keeps a reference to 'window', which must outlive this. Throws std::invalid_argument if
  // 'options' or 'fov' does not validate.
  ViewpointCost(const OccupancyGrid& window, const FovOptions& fov,
                const ViewpointCostOptions& options);
  ViewpointCost(OccupancyGrid&& window, const FovOptions& fov,
                const ViewpointCostOptions& options) = delete;

  const ViewpointCostOptions& options() const { return options_; }

  // Scores 'viewpoint' for a robot at 'robot' on 'map' (built on the window) and 'clearance'
  // (the window's distance field).
  Terms evaluate(const Pose2& viewpoint, const Pose2& robot, const ProbabilityMap& map,
                 const DistanceField& clearance);
  // J_quality of 'viewpoint' on 'map', per 'quality_mode'.
  double quality(const Pose2& viewpoint, const ProbabilityMap& map);

 private:
  double ray_fan_quality(const Pose2& viewpoint, const ProbabilityMap& map) const;
  double paper_fov_quality(const Pose2& viewpoint, const ProbabilityMap& map);

  const OccupancyGrid* window_;
  FovOptions fov_;
  ViewpointCostOptions options_;
  int samples_per_ray_;
  std::vector<Eigen::Vector2d> ray_directions_;  // Per ray, one step in the camera frame, cells.
  std::vector<std::uint8_t> blocking_;           // 1 where a window cell stops rays.
  FovRasterizer rasterizer_;
  std::vector<std::int32_t> fov_cells_;  // Scratch for kPaperFovSum.
};

}  // namespace vlpg

#endif  // VLPG_CORE_SEARCH_VIEWPOINT_COST_H_
