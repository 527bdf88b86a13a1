#include "core/perception/clip/pil_bicubic_resize.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace vlpg {
namespace {

std::vector<int> row_values(const cv::Mat& image, int row) {
  std::vector<int> values;
  values.reserve(static_cast<std::size_t>(image.cols));
  for (int x = 0; x < image.cols; ++x) values.push_back(image.at<std::uint8_t>(row, x));
  return values;
}

TEST(PilBicubicResizeTest, KernelIsKeysCubicWithAMinusHalf) {
  EXPECT_DOUBLE_EQ(pil_bicubic_kernel(0.0), 1.0);
  EXPECT_DOUBLE_EQ(pil_bicubic_kernel(1.0), 0.0);
  EXPECT_DOUBLE_EQ(pil_bicubic_kernel(-0.25), 0.8671875);
  EXPECT_DOUBLE_EQ(pil_bicubic_kernel(1.25), -0.0703125);
  EXPECT_DOUBLE_EQ(pil_bicubic_kernel(2.0), 0.0);
}

// Upscaling [0, 0, 255, 255] by 2: output pixel 3 is centred at input x = 1.75 - 0.5, its taps are
// inputs 0..3 at distances -1.25, -0.25, 0.75, 1.75 with weights -0.0703125, 0.8671875,
// 0.2265625, -0.0234375 (sum 1), so it is 255 * 0.203125 = 51.8 -> 52; pixel 4 mirrors it:
// 255 * 0.796875 = 203.2 -> 203. (OpenCV's INTER_CUBIC, a = -0.75, gives other values.)
TEST(PilBicubicResizeTest, UpscalesAStepAsDerivedByHand) {
  const cv::Mat step = (cv::Mat_<std::uint8_t>(1, 4) << 0, 0, 255, 255);
  const cv::Mat out = pil_bicubic_resize(step, {8, 1});
  ASSERT_EQ(out.size(), cv::Size(8, 1));
  EXPECT_EQ(out.at<std::uint8_t>(0, 3), 52);
  EXPECT_EQ(out.at<std::uint8_t>(0, 4), 203);
  EXPECT_EQ(out.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(out.at<std::uint8_t>(0, 7), 255);
}

// Downscaling by 2 widens the kernel to 8 taps; away from the borders the normalized weights are
// symmetric about the output centre (input x = 2 * xx + 0.5), so a ramp v = 16 x maps exactly to
// 16 * (2 xx + 0.5) = 32 xx + 8.
TEST(PilBicubicResizeTest, DownscalesARampToItsValueAtTheOutputCentre) {
  cv::Mat ramp(3, 16, CV_8UC1);
  for (int y = 0; y < ramp.rows; ++y) {
    for (int x = 0; x < ramp.cols; ++x)
      ramp.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(16 * x);
  }
  const cv::Mat out = pil_bicubic_resize(ramp, {8, 3});
  const std::vector<int> row = row_values(out, 1);
  for (int xx = 2; xx <= 5; ++xx) EXPECT_EQ(row[static_cast<std::size_t>(xx)], 32 * xx + 8) << xx;
}

// Both passes, uint8 in between: v = 8 x + 8 y gives 16 (xx + yy) + 8 inside the borders.
TEST(PilBicubicResizeTest, DownscalesA2dRampInBothPasses) {
  cv::Mat ramp(16, 16, CV_8UC3);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const auto v = static_cast<std::uint8_t>(8 * x + 8 * y);
      ramp.at<cv::Vec3b>(y, x) = {v, v, v};
    }
  }
  const cv::Mat out = pil_bicubic_resize(ramp, {8, 8});
  for (int yy = 2; yy <= 5; ++yy) {
    for (int xx = 2; xx <= 5; ++xx) {
      EXPECT_EQ(out.at<cv::Vec3b>(yy, xx),
                cv::Vec3b::all(static_cast<std::uint8_t>(16 * (xx + yy) + 8)))
          << xx << "," << yy;
    }
  }
}

TEST(PilBicubicResizeTest, KeepsConstantImagesExactAndCopiesAtTheSameSize) {
  const cv::Mat constant(37, 53, CV_8UC3, cv::Scalar(0, 128, 255));
  const cv::Mat down = pil_bicubic_resize(constant, {11, 7});
  const cv::Mat up = pil_bicubic_resize(constant, {100, 90});
  EXPECT_EQ(cv::norm(down, cv::Mat(7, 11, CV_8UC3, cv::Scalar(0, 128, 255)), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(up, cv::Mat(90, 100, CV_8UC3, cv::Scalar(0, 128, 255)), cv::NORM_INF), 0.0);
  const cv::Mat same = pil_bicubic_resize(constant, constant.size());
  EXPECT_NE(same.data, constant.data);
  EXPECT_EQ(cv::norm(same, constant, cv::NORM_INF), 0.0);
}

// Pillow 9.4.0's Image.frombytes("RGB", (9, 7), v).resize((4, 3), Image.BICUBIC) of the pattern
// v(x, y, c) = (37 x + 91 y + 53 c) mod 256, row-major, channels interleaved.
TEST(PilBicubicResizeTest, MatchesPillowOnAPatternImage) {
  cv::Mat pattern(7, 9, CV_8UC3);
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 9; ++x) {
      for (int c = 0; c < 3; ++c) {
        pattern.at<cv::Vec3b>(y, x)[c] =
            static_cast<std::uint8_t>((37 * x + 91 * y + 53 * c) % 256);
      }
    }
  }
  const std::vector<int> pillow = {91,  124, 136, 132, 160, 132, 131, 128, 136, 101, 117, 147,
                                   114, 131, 139, 108, 126, 126, 127, 152, 131, 129, 130, 149,
                                   128, 135, 139, 112, 133, 153, 116, 129, 119, 128, 140, 128};
  const cv::Mat out = pil_bicubic_resize(pattern, {4, 3});
  ASSERT_TRUE(out.isContinuous());
  EXPECT_EQ(std::vector<int>(out.data, out.data + out.total() * 3), pillow);
}

TEST(PilBicubicResizeTest, RejectsBadInputs) {
  EXPECT_THROW(pil_bicubic_resize(cv::Mat(), {4, 4}), std::invalid_argument);
  EXPECT_THROW(pil_bicubic_resize(cv::Mat(4, 4, CV_32FC1), {2, 2}), std::invalid_argument);
  EXPECT_THROW(pil_bicubic_resize(cv::Mat(4, 4, CV_8UC1), {0, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
