#include "core/perception/image_decode.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace vlpg {
namespace {

std::vector<unsigned char> encode(const cv::Mat& image, const std::string& ext) {
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(ext, image, bytes));
  return bytes;
}

cv::Mat test_image(int width, int height) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(10, 120, 240));
  cv::circle(image, {width / 2, height / 2}, std::min(width, height) / 4, cv::Scalar(0, 0, 0), -1);
  return image;
}

TEST(ImageDecodeTest, ReadsTheSizeOfJpegAndPngHeaders) {
  const auto jpeg = read_image_header(encode(test_image(64, 48), ".jpg"));
  ASSERT_TRUE(jpeg);
  EXPECT_EQ(jpeg->format, ImageHeader::Format::kJpeg);
  EXPECT_EQ(jpeg->width, 64);
  EXPECT_EQ(jpeg->height, 48);
  const auto png = read_image_header(encode(test_image(9, 7), ".png"));
  ASSERT_TRUE(png);
  EXPECT_EQ(png->format, ImageHeader::Format::kPng);
  EXPECT_EQ(png->width, 9);
  EXPECT_EQ(png->height, 7);
}

TEST(ImageDecodeTest, DecodesACameraFrameToBgr) {
  const cv::Mat image = decode_image(encode(test_image(320, 240), ".jpg"));
  EXPECT_EQ(image.cols, 320);
  EXPECT_EQ(image.rows, 240);
  EXPECT_EQ(image.type(), CV_8UC3);
}

TEST(ImageDecodeTest, RefusesOtherFormatsAndCutHeaders) {
  EXPECT_FALSE(read_image_header(encode(test_image(8, 8), ".bmp")));
  EXPECT_THROW(decode_image(encode(test_image(8, 8), ".bmp")), ImageDecodeError);
  std::vector<unsigned char> jpeg = encode(test_image(16, 16), ".jpg");
  jpeg.resize(4);
  EXPECT_FALSE(read_image_header(jpeg));
  EXPECT_THROW(decode_image(jpeg), ImageDecodeError);
  EXPECT_THROW(decode_image(std::vector<unsigned char>{}), ImageDecodeError);
}

TEST(ImageDecodeTest, RefusesAHeaderLargerThanTheLimitsBeforeDecoding) {
  // The fuzzer's finding: 652 bytes whose frame header declares 30000 x 30000 pixels; OpenCV
  // would allocate 2.7 GB for it.
  std::ifstream in(VLPG_SOURCE_DIR "/tests/fuzz/corpus/jpeg_decode/sof_30000x30000.jpg",
                   std::ios::binary);
  ASSERT_TRUE(in) << "the fuzzer's reproducer is missing";
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
  const auto header = read_image_header(bytes);
  ASSERT_TRUE(header);
  EXPECT_EQ(header->width, 30000);
  EXPECT_EQ(header->height, 30000);
  try {
    decode_image(bytes);
    FAIL() << "a 900 MP image was decoded";
  } catch (const ImageDecodeError& e) {
    EXPECT_NE(std::string(e.what()).find("30000 x 30000"), std::string::npos) << e.what();
  }
  // The limits are the caller's: a tiny limit refuses an ordinary frame the same way.
  EXPECT_THROW(decode_image(encode(test_image(64, 48), ".jpg"), {.max_side_px = 32}),
               ImageDecodeError);
  EXPECT_THROW(decode_image(encode(test_image(64, 48), ".jpg"), {.max_pixels = 1000}),
               ImageDecodeError);
}

TEST(ImageDecodeTest, RefusesCorruptDataWithAValidHeader) {
  // A PNG cut after its IHDR chunk (signature 8 + chunk 25 bytes): the header reads, no pixel does.
  std::vector<unsigned char> png = encode(test_image(64, 48), ".png");
  png.resize(33);
  ASSERT_TRUE(read_image_header(png));
  EXPECT_THROW(decode_image(png), ImageDecodeError);
}

}  // namespace
}  // namespace vlpg
