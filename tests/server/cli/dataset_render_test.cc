#include "server/cli/dataset_render.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/db/db_test_util.h"

namespace vlpg::server {
namespace {

std::vector<nlohmann::json> labels_of(const std::filesystem::path& dir) {
  std::ifstream in(dir / "labels.jsonl");
  std::vector<nlohmann::json> labels;
  for (std::string line; std::getline(in, line);) labels.push_back(nlohmann::json::parse(line));
  return labels;
}

DatasetRenderOptions small_render(const std::filesystem::path& out) {
  DatasetRenderOptions o;
  o.world = std::filesystem::path(VLPG_SOURCE_DIR) / "server/worlds/two_bedroom_house";
  o.out = out;
  o.frames = 12;
  o.seed = 5;
  o.trajectory_fraction = 0.0;  // Exploration is covered elsewhere; keep the test quick.
  o.test_fraction = 0.5;
  return o;
}

TEST(DatasetRenderTest, WritesFramesMasksAndLabelsThatAgree) {
  vlpg::testing::TempDir dir;
  std::ostringstream progress;
  ASSERT_EQ(render_dataset(small_render(dir.file("a")), progress), 12);
  const std::vector<nlohmann::json> labels = labels_of(dir.file("a"));
  ASSERT_EQ(labels.size(), 12u);
  int objects = 0, tests = 0;
  for (const nlohmann::json& label : labels) {
    tests += label["split"] == "test" ? 1 : 0;
    const cv::Mat frame = cv::imread((dir.file("a") / label["frame"].get<std::string>()).string());
    const cv::Mat mask = cv::imread((dir.file("a") / label["mask"].get<std::string>()).string(),
                                    cv::IMREAD_UNCHANGED);
    ASSERT_EQ(frame.type(), CV_8UC3);
    ASSERT_EQ(mask.type(), CV_8U);
    EXPECT_EQ(frame.cols, 640);
    EXPECT_EQ(mask.rows, 480);
    for (const nlohmann::json& o : label["objects"]) {
      ++objects;
      // The mask holds exactly the object's visible pixels, inside its box.
      const cv::Mat mine = mask == o["index"].get<int>() + 1;
      const double share = cv::countNonZero(mine) / double(mask.total());
      EXPECT_NEAR(share, o["share"].get<double>(), 1e-9) << o["name"];
      const auto& b = o["box"];
      const cv::Rect box(b[0].get<int>(), b[1].get<int>(), b[2].get<int>() - b[0].get<int>() + 1,
                         b[3].get<int>() - b[1].get<int>() + 1);
      EXPECT_EQ(cv::countNonZero(mine(box)), cv::countNonZero(mine)) << o["name"];
      EXPECT_GE(o["occluded"].get<double>(), 0.0);
      EXPECT_LT(o["occluded"].get<double>(), 1.0);
    }
  }
  EXPECT_GT(objects, 12);
  EXPECT_GT(tests, 0);
  EXPECT_LT(tests, 12);
}

TEST(DatasetRenderTest, OneSeedGivesTheSameFramesAndSplitsDoNotDependOnIt) {
  vlpg::testing::TempDir dir;
  std::ostringstream progress;
  render_dataset(small_render(dir.file("a")), progress);
  render_dataset(small_render(dir.file("b")), progress);
  EXPECT_EQ(labels_of(dir.file("a")), labels_of(dir.file("b")));
  DatasetRenderOptions other = small_render(dir.file("c"));
  other.seed = 6;
  render_dataset(other, progress);
  const std::vector<nlohmann::json> a = labels_of(dir.file("a")), c = labels_of(dir.file("c"));
  EXPECT_NE(a, c);
  // The split is a property of the place (a tile), not of the run.
  for (const auto& x : a) {
    for (const auto& y : c) {
      const double tile = other.split_tile_m;
      if (std::floor(x["pose"][0].get<double>() / tile) ==
              std::floor(y["pose"][0].get<double>() / tile) &&
          std::floor(x["pose"][1].get<double>() / tile) ==
              std::floor(y["pose"][1].get<double>() / tile)) {
        EXPECT_EQ(x["split"], y["split"]);
      }
    }
  }
}

TEST(DatasetRenderTest, RejectsBadOptions) {
  std::ostringstream progress;
  DatasetRenderOptions o;
  EXPECT_THROW(render_dataset(o, progress), std::invalid_argument);  // No --out.
  o.out = "/tmp/unused";
  o.frames = 0;
  EXPECT_THROW(render_dataset(o, progress), std::invalid_argument);
  o.frames = 1;
  o.test_fraction = 1.5;
  EXPECT_THROW(render_dataset(o, progress), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg::server
