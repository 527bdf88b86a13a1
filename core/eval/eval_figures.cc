#include "core/eval/eval_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/eval/ground_truth.h"
#include "core/eval/map_canvas.h"
#include "core/eval/sae.h"
#include "core/geometry/fov_rasterizer.h"
#include "core/options/option_checks.h"
#include "core/sim/category_palette.h"
#include "core/sim/concept_space.h"
#include "core/sim/object_match.h"

namespace vlpg {
namespace {

const cv::Scalar kWhite{255, 255, 255};
const cv::Scalar kBlack{0, 0, 0};
const cv::Scalar kText{40, 40, 40};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kViewpointArrowM = 0.6;  // Length of a viewpoint arrow, m.
constexpr int kLegendBarHeightPx = 120;
constexpr int kMinFigureHeightPx = 330;  // Room for the legend below a small map.

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

cv::Scalar to_scalar(const cv::Vec3b& c) { return cv::Scalar(c[0], c[1], c[2]); }

// The heatmap colours of p_l = k / 255 for k in 0..255 (OpenCV's JET: blue 0, red 1).
std::vector<cv::Scalar> heat_lut() {
  cv::Mat1b ramp(1, 256);
  for (int k = 0; k < 256; ++k) ramp(0, k) = static_cast<std::uint8_t>(k);
  cv::Mat3b bgr;
  cv::applyColorMap(ramp, bgr, cv::COLORMAP_JET);
  std::vector<cv::Scalar> lut;
  for (int k = 0; k < 256; ++k) lut.push_back(to_scalar(bgr(0, k)));
  return lut;
}

std::size_t heat_index(double p) {
  return static_cast<std::size_t>(std::lround(std::clamp(p, 0.0, 1.0) * 255.0));
}

void draw_heatmap(MapCanvas& canvas, const ProbabilityMapSnapshot& map, double alpha) {
  require(map.width >= 0 && map.height >= 0 &&
              map.p_l.size() ==
                  static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height),
          "draw_episode_figure: probability map p_l does not hold width * height values");
  cv::Mat layer(canvas.image().size(), CV_8UC3, kBlack);
  cv::Mat mask(canvas.image().size(), CV_8UC1, cv::Scalar(0));
  const std::vector<cv::Scalar> lut = heat_lut();
  const double r = map.resolution_m;
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      const auto k = static_cast<std::size_t>(j) * static_cast<std::size_t>(map.width) +
                     static_cast<std::size_t>(i);
      std::vector<cv::Point> corners;
      for (const auto& [dx, dy] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
        const Eigen::Vector2d local((i + dx) * r, (j + dy) * r);
        corners.push_back(canvas.to_pixel_int(map.origin.transform_point(local)));
      }
      cv::fillConvexPoly(layer, corners, lut[heat_index(map.p_l[k])]);
      cv::fillConvexPoly(mask, corners, cv::Scalar(255));
    }
  }
  canvas.blend(layer, mask, alpha);
}

void draw_fov(MapCanvas& canvas, const OccupancyGrid& map, const Pose2& pose,
              const EvalFigureOptions& options) {
  const double hfov = options.camera.hfov_rad;
  const double range = options.camera.max_range_m;
  FovRasterizer rasterizer(map, FovOptions{hfov, range, true});
  cv::Mat layer(canvas.image().size(), CV_8UC3, options.fov_color);
  cv::Mat mask(canvas.image().size(), CV_8UC1, cv::Scalar(0));
  for (const std::int32_t i : rasterizer.rasterize(pose)) {
    cv::rectangle(mask, canvas.cell_rect(map.cell_of_index(i)), cv::Scalar(255), cv::FILLED);
  }
  canvas.blend(layer, mask, options.fov_alpha);
  // The outline shows the wedge, clipped by the map, above a heatmap that drowns the tint.
  std::vector<std::vector<cv::Point>> outline;
  cv::findContours(mask, outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(canvas.image(), outline, -1, options.fov_color, 2, cv::LINE_AA);
}

void draw_footprint(MapCanvas& canvas, const WorldObject& object, const Eigen::Vector2d& shift) {
  std::vector<cv::Point> corners;
  for (const Eigen::Vector2d& c : object.footprint)
    corners.push_back(canvas.to_pixel_int(c + shift));
  const cv::Vec3b color = category_color(normalize_words(object.category));
  if (corners.size() >= 3) {
    cv::fillPoly(canvas.image(), std::vector<std::vector<cv::Point>>{corners}, to_scalar(color));
    cv::polylines(canvas.image(), corners, true, kBlack, 1, cv::LINE_AA);
  }
}

// The queried object's instances; where the record holds instance centres (e.g. a displaced
// object), each is drawn as the nearest world instance's footprint moved to that centre.
void draw_objects(MapCanvas& canvas, const World& world, const EpisodeRecord& record) {
  const std::vector<std::int32_t> named =
      objects_named_by(world.objects, object_phrase_of_prompt(record.object));
  if (named.empty()) {  // Not in this world: only the recorded centres can be shown.
    const cv::Scalar color = to_scalar(category_color(object_phrase_of_prompt(record.object)));
    for (const Pose2& center : record.objects) {
      cv::circle(canvas.image(), canvas.to_pixel_int(center.translation()), 6, color, cv::FILLED);
    }
    return;
  }
  if (record.objects.empty()) {
    for (const std::int32_t i : named) {
      draw_footprint(canvas, world.objects[static_cast<std::size_t>(i)], Eigen::Vector2d::Zero());
    }
    return;
  }
  for (const Pose2& center : record.objects) {
    const WorldObject* nearest = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const std::int32_t i : named) {
      const WorldObject& o = world.objects[static_cast<std::size_t>(i)];
      const double d = (object_center(o) - center.translation()).norm();
      if (d < best) {
        best = d;
        nearest = &o;
      }
    }
    draw_footprint(canvas, *nearest, center.translation() - object_center(*nearest));
    cv::circle(canvas.image(), canvas.to_pixel_int(center.translation()), 3, kBlack, cv::FILLED);
  }
}

void draw_path(MapCanvas& canvas, const EpisodeRecord& record, const EvalFigureOptions& options) {
  std::vector<cv::Point> points;
  for (const Pose2& p : record.trajectory) points.push_back(canvas.to_pixel_int(p.translation()));
  if (points.size() >= 2) {
    cv::polylines(canvas.image(), points, false, options.trajectory_color,
                  options.trajectory_thickness_px, cv::LINE_8);
  }
  const cv::Point start = canvas.to_pixel_int(record.start.translation());
  const Eigen::Vector2d heading(std::cos(record.start.theta), std::sin(record.start.theta));
  cv::line(canvas.image(), start, canvas.to_pixel_int(record.start.translation() + 0.35 * heading),
           kBlack, 2, cv::LINE_AA);
  cv::circle(canvas.image(), start, 7, options.start_color, cv::FILLED, cv::LINE_AA);
  cv::circle(canvas.image(), start, 7, kBlack, 1, cv::LINE_AA);
  cv::circle(canvas.image(), canvas.to_pixel_int(record.final_pose.translation()), 5,
             options.trajectory_color, cv::FILLED, cv::LINE_AA);
}

void draw_viewpoints(MapCanvas& canvas, const EpisodeRecord& record,
                     const EvalFigureOptions& options) {
  for (std::size_t k = 0; k < record.viewpoints.size(); ++k) {
    const Pose2& v = record.viewpoints[k];
    const Eigen::Vector2d tip =
        v.translation() + kViewpointArrowM * Eigen::Vector2d(std::cos(v.theta), std::sin(v.theta));
    const cv::Point tail = canvas.to_pixel_int(v.translation());
    cv::arrowedLine(canvas.image(), tail, canvas.to_pixel_int(tip), options.viewpoint_color, 2,
                    cv::LINE_AA, 0, 0.3);
    cv::putText(canvas.image(), std::to_string(k + 1), tail + cv::Point(-14, -6), kFont,
                options.font_scale, options.viewpoint_color, 2, cv::LINE_AA);
  }
}

// One legend line at row 'y' of 'panel': a symbol drawn by 'symbol' in [x, x + 24], then 'text'.
template <typename Symbol>
void legend_entry(cv::Mat& panel, int& y, const std::string& text, double scale, Symbol symbol) {
  symbol(cv::Point(12, y), cv::Point(36, y));
  cv::putText(panel, text, cv::Point(44, y + 5), kFont, scale, kText, 1, cv::LINE_AA);
  y += 24;
}

cv::Mat draw_legend(int height, const EpisodeRecord& record, const EvalFigureOptions& o) {
  cv::Mat panel(height, o.legend_width_px, CV_8UC3, kWhite);
  const double s = o.font_scale;
  int y = 22;
  legend_entry(panel, y, "trajectory", s, [&](cv::Point a, cv::Point b) {
    cv::line(panel, a, b, o.trajectory_color, o.trajectory_thickness_px);
  });
  legend_entry(panel, y, "start", s, [&](cv::Point a, cv::Point b) {
    cv::circle(panel, (a + b) / 2, 7, o.start_color, cv::FILLED, cv::LINE_AA);
  });
  legend_entry(panel, y, "viewpoints 1..n", s, [&](cv::Point a, cv::Point b) {
    cv::arrowedLine(panel, a, b, o.viewpoint_color, 2, cv::LINE_AA, 0, 0.3);
  });
  legend_entry(panel, y, "final FOV", s, [&](cv::Point a, cv::Point b) {
    cv::rectangle(panel, a - cv::Point(0, 7), b + cv::Point(0, 7), o.fov_color, cv::FILLED);
  });
  const cv::Vec3b c = category_color(object_phrase_of_prompt(record.object));
  legend_entry(panel, y, record.object, s, [&](cv::Point a, cv::Point b) {
    cv::rectangle(panel, a - cv::Point(0, 7), b + cv::Point(0, 7), to_scalar(c), cv::FILLED);
  });
  if (!record.probability_map) return panel;
  cv::putText(panel, "p_l (local search)", cv::Point(12, y + 8), kFont, s, kText, 1, cv::LINE_AA);
  const int top = y + 22;
  const std::vector<cv::Scalar> lut = heat_lut();
  for (int k = 0; k < kLegendBarHeightPx; ++k) {
    const double p = 1.0 - static_cast<double>(k) / (kLegendBarHeightPx - 1);
    cv::line(panel, cv::Point(12, top + k), cv::Point(36, top + k), lut[heat_index(p)]);
  }
  cv::rectangle(panel, cv::Point(12, top), cv::Point(36, top + kLegendBarHeightPx - 1), kBlack);
  for (const double p : {1.0, 0.5, 0.0}) {
    const int row = top + static_cast<int>(std::lround((1.0 - p) * (kLegendBarHeightPx - 1)));
    cv::putText(panel,
                p == 1.0   ? "1.0"
                : p == 0.5 ? "0.5"
                           : "0.0",
                cv::Point(44, row + 5), kFont, s, kText, 1, cv::LINE_AA);
  }
  return panel;
}

// The title bar of one tile: what ran, and how it ended.
cv::Mat tile_title(int width, int height, const EpisodeRecord& r, double scale) {
  cv::Mat bar(height, width, CV_8UC3, cv::Scalar(245, 245, 245));
  const std::string what =
      r.method + " | " + r.object + " | " + r.perturbation + " | seed " + std::to_string(r.seed);
  char score[96];
  std::snprintf(score, sizeof(score), "%s  SAE term %.2f  err %.1f deg",
                r.outcome.empty() ? (r.success ? "succeeded" : "failed") : r.outcome.c_str(),
                sae_term(r.success, r.angular_error_deg), r.angular_error_deg);
  const cv::Scalar verdict = r.success ? cv::Scalar(0, 140, 0) : cv::Scalar(0, 0, 200);
  cv::putText(bar, what, cv::Point(8, height / 2 - 4), kFont, scale, kText, 1, cv::LINE_AA);
  cv::putText(bar, score, cv::Point(8, height - 8), kFont, scale, verdict, 1, cv::LINE_AA);
  return bar;
}

cv::Mat scaled_to_width(const cv::Mat& image, int width) {
  const double f = static_cast<double>(width) / image.cols;
  cv::Mat out;
  cv::resize(image, out,
             cv::Size(width, std::max(1, static_cast<int>(std::lround(image.rows * f)))), 0.0, 0.0,
             cv::INTER_AREA);
  return out;
}

}  // namespace

void EvalFigureOptions::validate() const {
  const OptionChecks checks("EvalFigureOptions");
  checks.positive(pixels_per_meter, "pixels_per_meter");
  checks.non_negative(margin_m, "margin_m");
  camera.validate();
  checks.probability(heatmap_alpha, "heatmap_alpha");
  checks.probability(fov_alpha, "fov_alpha");
  checks.require(trajectory_thickness_px >= 1, "trajectory_thickness_px", trajectory_thickness_px,
                 ">= 1");
  checks.require(legend_width_px >= 120, "legend_width_px", legend_width_px, ">= 120");
  checks.require(font_scale > 0.0, "font_scale", font_scale, "> 0");
}

cv::Mat draw_episode_figure(const World& world, const EpisodeRecord& record,
                            const EvalFigureOptions& options) {
  options.validate();
  const OccupancyGrid& map = world.map;
  const int margin = static_cast<int>(std::ceil(options.margin_m / map.resolution()));
  MapCanvas canvas(map, MapCanvas::known_cells(map, margin),
                   options.pixels_per_meter * map.resolution());
  if (record.probability_map) draw_heatmap(canvas, *record.probability_map, options.heatmap_alpha);
  draw_fov(canvas, map, record.final_pose, options);
  draw_objects(canvas, world, record);
  draw_path(canvas, record, options);
  draw_viewpoints(canvas, record, options);
  const int height = std::max(canvas.image().rows, kMinFigureHeightPx);
  cv::Mat map_part(height, canvas.image().cols, CV_8UC3, kWhite);
  canvas.image().copyTo(map_part(cv::Rect(0, 0, canvas.image().cols, canvas.image().rows)));
  cv::Mat figure;
  cv::hconcat(map_part, draw_legend(height, record, options), figure);
  return figure;
}

void GridFigureOptions::validate() const {
  const OptionChecks checks("GridFigureOptions");
  tile.validate();
  checks.require(columns >= 1, "columns", columns, ">= 1");
  checks.require(tile_width_px >= 100, "tile_width_px", tile_width_px, ">= 100");
  checks.require(title_height_px >= 20, "title_height_px", title_height_px, ">= 20");
  checks.require(header_height_px >= 20, "header_height_px", header_height_px, ">= 20");
}

cv::Mat draw_episode_grid(const World& world, const std::vector<EpisodeRecord>& episodes,
                          const std::string& title, const GridFigureOptions& options) {
  options.validate();
  require(!episodes.empty(), "draw_episode_grid: no episodes");
  std::vector<cv::Mat> tiles;
  int tile_height = 0;
  for (const EpisodeRecord& r : episodes) {
    cv::Mat body =
        scaled_to_width(draw_episode_figure(world, r, options.tile), options.tile_width_px);
    cv::Mat tile;
    cv::vconcat(
        tile_title(options.tile_width_px, options.title_height_px, r, options.tile.font_scale),
        body, tile);
    tile_height = std::max(tile_height, tile.rows);
    tiles.push_back(tile);
  }
  const int columns = std::min<int>(options.columns, static_cast<int>(tiles.size()));
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  const int width = columns * options.tile_width_px;
  cv::Mat grid(options.header_height_px + rows * tile_height, width, CV_8UC3, kWhite);
  cv::putText(grid, title, cv::Point(10, options.header_height_px - 12), kFont,
              1.4 * options.tile.font_scale, kBlack, 2, cv::LINE_AA);
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const int col = static_cast<int>(k) % columns;
    const int row = static_cast<int>(k) / columns;
    const cv::Rect at(col * options.tile_width_px, options.header_height_px + row * tile_height,
                      tiles[k].cols, tiles[k].rows);
    tiles[k].copyTo(grid(at));
    cv::rectangle(grid, at, cv::Scalar(200, 200, 200), 1);
  }
  return grid;
}

}  // namespace vlpg
