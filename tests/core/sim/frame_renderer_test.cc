#include "core/sim/frame_renderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/sim/category_palette.h"
#include "core/sim/column_camera.h"
#include "server/world/world_json.h"

namespace vlpg {
namespace {

class FrameRendererTest : public ::testing::Test {
 protected:
  std::int32_t index_of(const std::string& name) const {
    for (std::size_t k = 0; k < world_.objects.size(); ++k) {
      if (world_.objects[k].name == name) return static_cast<std::int32_t>(k);
    }
    return kNoObjectHit;
  }
  const World world_ = server::load_world(VLPG_SHARED_DIR "/worlds/aws_small_house");
};

int hue_of(const cv::Vec3b& bgr) {
  cv::Mat3b hsv;
  cv::cvtColor(cv::Mat3b(1, 1, bgr), hsv, cv::COLOR_BGR2HSV);
  return hsv(0, 0)[0];
}

TEST(CategoryPaletteTest, ColoursAreStableAndDistinct) {
  EXPECT_EQ(category_color("refrigerator"), category_color("refrigerator"));
  EXPECT_NE(category_color("refrigerator"), category_color("oven"));
  EXPECT_EQ(category_color("some unknown thing"), category_color("some unknown thing"));
  EXPECT_NE(category_color("lamp"), category_color("ball"));
}

TEST_F(FrameRendererTest, RefrigeratorColourAppearsInsideItsExtent) {
  const std::int32_t fridge = index_of("Refrigerator_01_001");
  ASSERT_NE(fridge, kNoObjectHit);
  std::vector<ColumnSpan> spans;
  const CameraView view = ColumnCamera(world_, {}).render_view({7.0, -1.03, 0.0}, spans);
  const cv::Mat frame = render_frame(view, spans, world_);
  EXPECT_EQ(frame.type(), CV_8UC3);
  EXPECT_EQ(frame.cols, 640);
  EXPECT_EQ(frame.rows, 480);
  const VisibleObject* seen = nullptr;
  for (const VisibleObject& v : view.objects) {
    if (v.object == fridge) seen = &v;
  }
  ASSERT_NE(seen, nullptr);
  const int hue = hue_of(category_color("refrigerator"));
  int matching = 0;
  for (int v = seen->v_min; v <= seen->v_max; ++v) {
    for (int u = seen->u_min; u <= seen->u_max; ++u) {
      const cv::Vec3b& pixel = frame.at<cv::Vec3b>(v, u);
      if (pixel[0] + pixel[1] + pixel[2] > 60 && std::abs(hue_of(pixel) - hue) <= 2) ++matching;
    }
  }
  const int box_area = (seen->u_max - seen->u_min + 1) * (seen->v_max - seen->v_min + 1);
  EXPECT_GT(matching, box_area / 2);
  // Outside its columns the frame shows no refrigerator colour.
  const cv::Vec3b corner = frame.at<cv::Vec3b>(240, 0);
  EXPECT_GT(std::abs(hue_of(corner) - hue), 2);
}

TEST_F(FrameRendererTest, FramesEncodeAsPngAndJpegAndOneExampleIsSaved) {
  std::vector<ColumnSpan> spans;
  // The living room from its south-east corner: TV cabinet, television, portraits and the sofa.
  const CameraView view = ColumnCamera(world_, {}).render_view({3.2, -4.0, -2.8}, spans);
  FrameStyle style;
  style.draw_boxes = true;
  const cv::Mat frame = render_frame(view, spans, world_, style);
  std::vector<std::uint8_t> png;
  std::vector<std::uint8_t> jpg;
  EXPECT_TRUE(cv::imencode(".png", frame, png));
  EXPECT_TRUE(cv::imencode(".jpg", frame, jpg));
  EXPECT_FALSE(png.empty());
  EXPECT_FALSE(jpg.empty());
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "vlpg_frame_example.png";
  ASSERT_TRUE(cv::imwrite(path.string(), frame));
  std::printf("example frame (%zu objects visible): %s\n", view.objects.size(),
              path.string().c_str());
}

TEST_F(FrameRendererTest, RejectsSpansOutsideTheImageAndBadStyles) {
  CameraView view;
  view.image_width = 4;
  view.image_height = 3;
  const std::vector<ColumnSpan> outside = {{4, 0, 1, kNoObjectHit, 1.0}};
  EXPECT_THROW(render_frame(view, outside, world_), std::invalid_argument);
  const std::vector<ColumnSpan> unknown = {{0, 0, 1, 100000, 1.0}};
  EXPECT_THROW(render_frame(view, unknown, world_), std::invalid_argument);
  FrameStyle style;
  style.shade_range_m = 0.0;
  try {
    render_frame(view, {}, world_, style);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("shade_range_m"), std::string::npos);
  }
}

TEST(DrawBoxTest, OutlinesTheExtent) {
  cv::Mat image(50, 50, CV_8UC3, cv::Scalar(0, 0, 0));
  draw_box(image, 10, 20, 30, 40, "", {0, 255, 255});
  EXPECT_EQ(image.at<cv::Vec3b>(20, 10), cv::Vec3b(0, 255, 255));
  EXPECT_EQ(image.at<cv::Vec3b>(40, 30), cv::Vec3b(0, 255, 255));
  EXPECT_EQ(image.at<cv::Vec3b>(30, 20), cv::Vec3b(0, 0, 0));
}

}  // namespace
}  // namespace vlpg
