#include "core/perception/clip/clip_preprocess.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/perception/clip/pil_bicubic_resize.h"

namespace vlpg {
namespace {

// What ToTensor + Normalize give for the 8-bit value 'v' of RGB channel 'c', in float32.
float normalized(int v, int c) {
  return (static_cast<float>(v) / 255.0f - kClipMeanRgb[c]) / kClipStdRgb[c];
}

float at(const ClipImage& image, int c, int y, int x) {
  const int r = image.resolution;
  return image.chw[(static_cast<std::size_t>(c) * r + y) * r + x];
}

// A BGR image whose every channel holds 10 times the column index.
cv::Mat column_coded(int rows, int cols) {
  cv::Mat image(rows, cols, CV_8UC3);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x)
      image.at<cv::Vec3b>(y, x) = cv::Vec3b::all(static_cast<std::uint8_t>(10 * x));
  }
  return image;
}

TEST(ClipPreprocessTest, GivesASquareThreeChannelTensor) {
  const ClipImage image = clip_preprocess(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(7)), 224);
  EXPECT_EQ(image.resolution, 224);
  EXPECT_EQ(image.chw.size(), 3u * 224 * 224);
  EXPECT_EQ(clip_preprocess(cv::Mat(30, 20, CV_8UC1, cv::Scalar(1)), 5).chw.size(), 3u * 5 * 5);
}

TEST(ClipPreprocessTest, AConstantImageGivesExactlyItsNormalizedValueInRgbOrder) {
  const cv::Mat bgr(37, 71, CV_8UC3, cv::Scalar(10, 100, 200));  // B, G, R.
  const ClipImage image = clip_preprocess(bgr, 16);
  const int rgb[3] = {200, 100, 10};
  for (int c = 0; c < 3; ++c) {
    for (int y = 0; y < 16; ++y) {
      for (int x = 0; x < 16; ++x) ASSERT_EQ(at(image, c, y, x), normalized(rgb[c], c)) << c;
    }
  }
  EXPECT_FLOAT_EQ(normalized(255, 0), (1.0f - 0.48145466f) / 0.26862954f);
}

TEST(ClipPreprocessTest, AGrayImageFillsAllThreeChannels) {
  const ClipImage image = clip_preprocess(cv::Mat(8, 8, CV_8UC1, cv::Scalar(128)), 4);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(at(image, c, 2, 1), normalized(128, c));
}

// Already at the resolution on the shorter side, so only the crop acts. torchvision's offset is
// int(round(excess / 2)), Python rounding halves to even: 5 -> 2, 7 -> 4, 1 -> 0.
TEST(ClipPreprocessTest, CropsTheCentreWithTorchvisionRounding) {
  for (const auto& [cols, first_column] :
       {std::pair{9, 2}, std::pair{11, 4}, std::pair{5, 0}, std::pair{8, 2}}) {
    SCOPED_TRACE(cols);
    const ClipImage image = clip_preprocess(column_coded(4, cols), 4);
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ(at(image, 0, 1, x), normalized(10 * (first_column + x), 0));
  }
  // A portrait image is cropped in rows the same way.
  const cv::Mat portrait = column_coded(4, 11).t();
  const ClipImage image = clip_preprocess(portrait, 4);
  for (int y = 0; y < 4; ++y) EXPECT_EQ(at(image, 1, y, 0), normalized(10 * (4 + y), 1));
}

// The shorter side goes to the resolution, the longer to int(resolution * long / short): 30x20
// to 12 gives 18x12 (12 * 30 / 20 = 18) and crop offset 3; 31x20 gives int(18.6) = 18 too.
TEST(ClipPreprocessTest, ResizesTheShorterSideThenCrops) {
  cv::Mat image(20, 31, CV_8UC3);
  cv::randu(image, 0, 256);
  const cv::Mat resized = pil_bicubic_resize(image, {18, 12});
  const ClipImage out = clip_preprocess(image, 12);
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 12; ++x) {
      const cv::Vec3b& bgr = resized.at<cv::Vec3b>(y, x + 3);
      ASSERT_EQ(at(out, 0, y, x), normalized(bgr[2], 0));
      ASSERT_EQ(at(out, 2, y, x), normalized(bgr[0], 2));
    }
  }
}

// A horizontal ramp 8 x (columns 0..31, 16 rows) to resolution 8: scale 2 horizontally and
// vertically; away from the borders the widened kernel is symmetric, so output column xx is
// the ramp at input x = 2 xx + 0.5: 16 xx + 4 (see pil_bicubic_resize_test.cc). 16x32 -> 8x16,
// crop offset 4.
TEST(ClipPreprocessTest, ResizesAGradientToTheValuesDerivedByHand) {
  cv::Mat ramp(16, 32, CV_8UC3);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 32; ++x)
      ramp.at<cv::Vec3b>(y, x) = cv::Vec3b::all(static_cast<std::uint8_t>(8 * x));
  }
  const ClipImage image = clip_preprocess(ramp, 8);
  for (int x = 0; x < 8; ++x) {
    const int xx = x + 4;  // Column of the 16-wide resized image.
    for (int c = 0; c < 3; ++c) EXPECT_EQ(at(image, c, 3, x), normalized(16 * xx + 4, c)) << x;
  }
}

TEST(ClipPreprocessTest, RejectsBadInputsNamingTheProblem) {
  auto message = [](const cv::Mat& image, int resolution) {
    try {
      clip_preprocess(image, resolution);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(cv::Mat(), 224).find("empty"), std::string::npos);
  EXPECT_NE(message(cv::Mat(4, 4, CV_16UC3), 2).find("8-bit"), std::string::npos);
  EXPECT_NE(message(cv::Mat(4, 4, CV_32FC3), 2).find("8-bit"), std::string::npos);
  EXPECT_NE(message(cv::Mat(4, 4, CV_8UC4), 2).find("got 4"), std::string::npos);
  EXPECT_NE(message(cv::Mat(4, 4, CV_8UC3), 0).find("got 0"), std::string::npos);
  EXPECT_NE(message(cv::Mat(4, 4, CV_8UC3), -1).find("got -1"), std::string::npos);
}

}  // namespace
}  // namespace vlpg
