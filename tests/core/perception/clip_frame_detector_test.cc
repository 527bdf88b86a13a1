#include "core/perception/clip_frame_detector.h"

#include <gtest/gtest.h>

#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>

namespace vlpg {
namespace {

const std::string kClipDir = std::string(VLPG_SHARED_DIR) + "/clip/";
constexpr int kTinyTextHeads = 2;  // transformer_heads in the tiny references' config.

std::shared_ptr<const ClipEncoder> tiny_vit() {
  return std::make_shared<const ClipEncoder>(
      ClipEncoderOptions{kClipDir + "tiny/vit.safetensors",
                         kClipDir + "bpe_simple_vocab_16e6.txt.gz",
                         {1, kTinyTextHeads}});
}

cv::Mat frame_with_square(int u, int v, const cv::Scalar& bgr) {
  cv::Mat frame(96, 128, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(frame, cv::Rect(u, v, 40, 30), bgr, cv::FILLED);
  return frame;
}

TEST(ClipFrameDetectorTest, GivesClipDetectorsBoxesForEveryPhraseAndFrame) {
  const auto encoder = tiny_vit();
  ClipDetectorOptions options;
  options.relative_threshold = 0.4;
  const ClipDetector reference(encoder, options);
  const ClipFrameDetector cached(encoder, options);
  for (const std::string phrase : {"stove", "bar stool", "stove"}) {
    for (const cv::Mat& frame :
         {frame_with_square(5, 10, {0, 0, 255}), frame_with_square(80, 60, {255, 0, 0})}) {
      const std::optional<Detection> want = reference.detect(frame, phrase);
      const std::optional<Detection> got = cached.detect(frame, phrase);
      ASSERT_EQ(want.has_value(), got.has_value()) << phrase;
      if (!want) continue;
      EXPECT_EQ(got->u_min, want->u_min);
      EXPECT_EQ(got->v_min, want->v_min);
      EXPECT_EQ(got->u_max, want->u_max);
      EXPECT_EQ(got->v_max, want->v_max);
      EXPECT_DOUBLE_EQ(got->score, want->score);
      EXPECT_EQ(got->label, phrase);
    }
  }
}

TEST(ClipFrameDetectorTest, ReportsNothingBelowThePresenceThreshold) {
  ClipDetectorOptions options;
  options.min_peak_similarity = 1.0;  // No cell of a random model is that similar.
  const ClipFrameDetector detector(tiny_vit(), options);
  EXPECT_FALSE(detector.detect(frame_with_square(5, 10, {0, 0, 255}), "stove"));
}

TEST(ClipFrameDetectorTest, RejectsANullEncoderAndBadOptions) {
  EXPECT_THROW(ClipFrameDetector(nullptr, {}), std::invalid_argument);
  ClipDetectorOptions bad;
  bad.relative_threshold = 1.5;
  EXPECT_THROW(ClipFrameDetector(tiny_vit(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
