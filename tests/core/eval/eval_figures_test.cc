#include "core/eval/eval_figures.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/sim/category_palette.h"

namespace vlpg {
namespace {

// A 6 m x 4 m free room from (0, 0) with a wall border and a stove at (5, 2).
World room() {
  World world{OccupancyGrid::filled(120, 80, 0.05, {0.0, 0.0, 0.0}, OccupancyGrid::kFree), {}};
  for (int x = 0; x < 120; ++x) {
    world.map.set_value({x, 0}, 100);
    world.map.set_value({x, 79}, 100);
  }
  WorldObject stove;
  stove.name = "stove_1";
  stove.category = "stove";
  stove.pose = {5.0, 2.0, 0.0};
  stove.footprint = {{4.8, 1.8}, {5.2, 1.8}, {5.2, 2.2}, {4.8, 2.2}};
  stove.z_max = 0.9;
  world.objects.push_back(stove);
  return world;
}

EpisodeRecord record() {
  EpisodeRecord r;
  r.method = "vlpg_nav";
  r.object = "stove";
  r.perturbation = "nominal";
  r.seed = 3;
  r.success = true;
  r.outcome = "succeeded";
  r.angular_error_deg = 5.0;
  r.start = {1.0, 1.0, 0.0};
  r.final_pose = {3.0, 3.0, 0.0};
  for (int k = 0; k <= 20; ++k) r.trajectory.push_back({1.0 + 0.1 * k, 1.0, 0.0});
  for (int k = 0; k <= 20; ++k) r.trajectory.push_back({3.0, 1.0 + 0.1 * k, 0.0});
  r.viewpoints = {{3.0, 2.0, 0.0}, {3.0, 3.0, 0.0}};
  r.objects = {{5.0, 2.0, 0.0}};
  return r;
}

int count_color(const cv::Mat& image, const cv::Rect& box, const cv::Vec3b& color) {
  int n = 0;
  const cv::Mat roi = image(box & cv::Rect(0, 0, image.cols, image.rows));
  for (int r = 0; r < roi.rows; ++r) {
    for (int c = 0; c < roi.cols; ++c) n += roi.at<cv::Vec3b>(r, c) == color ? 1 : 0;
  }
  return n;
}

const cv::Vec3b kMagenta(255, 0, 255);

TEST(EvalFiguresTest, EpisodeFigureDrawsTrajectoryWhereItRan) {
  const World world = room();
  EvalFigureOptions options;
  options.margin_m = 0.0;
  const cv::Mat figure = draw_episode_figure(world, record(), options);
  ASSERT_EQ(figure.type(), CV_8UC3);
  // The map is 6 m x 4 m at 40 px/m, plus the legend panel; height padded for the legend.
  EXPECT_EQ(figure.cols, 240 + options.legend_width_px);
  EXPECT_EQ(figure.rows, std::max(160, 330));
  // The first leg runs at y = 1 m (image row 160 - 40 = 120) from x = 1.2 m to 2.8 m.
  EXPECT_GT(count_color(figure, cv::Rect(48, 118, 64, 5), kMagenta), 64);
  // Nowhere near the far corner of the room.
  EXPECT_EQ(count_color(figure, cv::Rect(200, 10, 30, 30), kMagenta), 0);
  // The stove's footprint (4.8..5.2, 1.8..2.2) shows in its category colour.
  EXPECT_GT(count_color(figure, cv::Rect(194, 74, 12, 12), category_color("stove")), 50);
  // The final FOV (from (3, 3) facing east, 90 deg, 4 m, up to the wall at x = 6 m) is outlined
  // ahead of the end pose, not behind it.
  const cv::Vec3b fov(0, 215, 255);
  EXPECT_GT(count_color(figure, cv::Rect(128, 0, 112, 160), fov), 50);
  EXPECT_EQ(count_color(figure, cv::Rect(0, 30, 100, 60), fov), 0);
  // The legend panel carries a trajectory sample.
  EXPECT_GT(count_color(figure, cv::Rect(240, 0, options.legend_width_px, 40), kMagenta), 10);
}

TEST(EvalFiguresTest, HeatmapIsPlacedAtItsWorldPosition) {
  const World world = room();
  EpisodeRecord r = record();
  r.trajectory.clear();
  r.viewpoints.clear();
  ProbabilityMapSnapshot map;
  map.width = 10;
  map.height = 10;
  map.resolution_m = 0.1;
  map.origin = {0.5, 2.5, 0.0};  // Covers x 0.5..1.5, y 2.5..3.5.
  map.p_l.assign(100, 1.0f);
  EvalFigureOptions options;
  options.margin_m = 0.0;
  const cv::Mat plain = draw_episode_figure(world, r, options);
  r.probability_map = map;
  const cv::Mat heat = draw_episode_figure(world, r, options);
  ASSERT_EQ(plain.size(), heat.size());
  // Inside the window (x 0.6..1.4 m -> columns 24..56, y 2.6..3.4 m -> rows 24..56) red rises.
  const cv::Vec3b in_plain = plain.at<cv::Vec3b>(40, 40);
  const cv::Vec3b in_heat = heat.at<cv::Vec3b>(40, 40);
  EXPECT_GT(in_heat[2], 100);
  EXPECT_LT(in_heat[0], in_plain[0]);
  // Outside it nothing changed.
  EXPECT_EQ(plain.at<cv::Vec3b>(140, 100), heat.at<cv::Vec3b>(140, 100));
  // A snapshot whose p_l does not fit its size is rejected.
  r.probability_map->p_l.pop_back();
  EXPECT_THROW(draw_episode_figure(world, r, options), std::invalid_argument);
}

TEST(EvalFiguresTest, RejectsBadOptions) {
  EvalFigureOptions options;
  options.pixels_per_meter = 0.0;
  EXPECT_THROW(draw_episode_figure(room(), record(), options), std::invalid_argument);
  GridFigureOptions grid;
  grid.columns = 0;
  EXPECT_THROW(draw_episode_grid(room(), {record()}, "t", grid), std::invalid_argument);
  EXPECT_THROW(draw_episode_grid(room(), {}, "t"), std::invalid_argument);
}

TEST(EvalFiguresTest, GridHasOneTilePerEpisode) {
  const World world = room();
  GridFigureOptions options;
  options.columns = 2;
  options.tile_width_px = 300;
  std::vector<EpisodeRecord> episodes(3, record());
  episodes[1].success = false;
  episodes[1].outcome = "not_found";
  const cv::Mat grid = draw_episode_grid(world, episodes, "VLPG-Nav (paper)", options);
  EXPECT_EQ(grid.cols, 600);
  // Two rows of tiles under the header; each tile is its title bar plus the scaled figure.
  const cv::Mat one = draw_episode_figure(world, episodes[0], options.tile);
  const int tile_rows = options.title_height_px + (one.rows * 300 + one.cols / 2) / one.cols;
  EXPECT_NEAR(grid.rows, options.header_height_px + 2 * tile_rows, 2);
  // The third tile (second row, first column) shows a trajectory; the empty fourth slot does not.
  const int second_row = options.header_height_px + tile_rows;
  EXPECT_GT(count_color(grid, cv::Rect(0, second_row, 300, tile_rows), kMagenta), 0);
  EXPECT_EQ(count_color(grid, cv::Rect(301, second_row + 1, 298, tile_rows - 2), kMagenta), 0);
}

}  // namespace
}  // namespace vlpg
