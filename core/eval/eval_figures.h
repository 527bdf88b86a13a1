#ifndef VLPG_CORE_EVAL_EVAL_FIGURES_H_
#define VLPG_CORE_EVAL_EVAL_FIGURES_H_

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/eval/episode_record.h"
#include "core/geometry/camera_model.h"
#include "core/sim/world.h"

namespace vlpg {

// How evaluation figures are drawn; colours are BGR.
struct EvalFigureOptions {
  double pixels_per_meter = 40.0;            // Output scale, px/m, > 0.
  double margin_m = 0.5;                     // Kept around the known part of the map, m, >= 0.
  CameraOptions camera;                      // Horizontal FOV and range of the final FOV wedge.
  double heatmap_alpha = 0.55;               // Weight of the probability map over the map, [0, 1].
  double fov_alpha = 0.35;                   // Weight of the final FOV tint, [0, 1].
  cv::Scalar trajectory_color{255, 0, 255};  // Magenta: no category or heatmap colour.
  cv::Scalar viewpoint_color{0, 0, 220};     // Red arrows, numbered in the order chosen.
  cv::Scalar start_color{0, 160, 0};         // Green start marker.
  cv::Scalar fov_color{0, 215, 255};         // Yellow final FOV.
  int trajectory_thickness_px = 2;           // px, >= 1.
  int legend_width_px = 190;                 // Panel right of the map, px, >= 120.
  double font_scale = 0.5;                   // cv::putText scale (Hershey simplex), > 0.

  // Throws std::invalid_argument naming the first field that is out of its range.
  void validate() const;
};

// A figure of one episode on 'world' (the world it ran in): the occupancy map (grey), the last
// probability map as a heatmap at its world position, the final FOV (clipped by the map), the
// queried object's instances in their category colour, the trajectory, the start marker, the
// chosen viewpoints as numbered arrows, and a legend panel with the heatmap's colour scale.
// Throws std::invalid_argument if 'options' does not validate.
cv::Mat draw_episode_figure(const World& world, const EpisodeRecord& record,
                            const EvalFigureOptions& options = {});

struct GridFigureOptions {
  EvalFigureOptions tile;     // How each episode is drawn.
  int columns = 3;            // Tiles per row, >= 1.
  int tile_width_px = 520;    // Each episode figure is scaled to this width, px, >= 100.
  int title_height_px = 46;   // Title bar above each tile, px, >= 20.
  int header_height_px = 40;  // Title bar of the whole figure, px, >= 20.

  // Throws std::invalid_argument naming the first field that is out of its range.
  void validate() const;
};

// A grid of episode figures, one tile per episode of 'episodes' in order, each under a title bar
// (method, object, perturbation, seed, outcome, SAE term), below a header naming 'title'.
// Throws std::invalid_argument if 'episodes' is empty or 'options' does not validate.
cv::Mat draw_episode_grid(const World& world, const std::vector<EpisodeRecord>& episodes,
                          const std::string& title, const GridFigureOptions& options = {});

}  // namespace vlpg

#endif  // VLPG_CORE_EVAL_EVAL_FIGURES_H_
