#include "core/perception/clip/clip_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>

#include "tests/core/perception/clip/clip_test_weights.h"

namespace vlpg {
namespace {

const std::string kClipDir = std::string(VLPG_SHARED_DIR) + "/clip/";
constexpr int kTinyTextHeads = 2;  // transformer_heads in the tiny references' config.

// A ViT CLIP whose answer is known: a patch's dense feature is the layer norm of its mean R, G
// and B values (channels 0-2), projected onto the first joint axes, and every text embeds to the
// first axis, so red patches are the most similar to any phrase.
TensorMap red_finding_weights() {
  constexpr int kWidth = 64, kEmbed = 32, kPatch = 8, kGrid = 4;
  const testing::TextShape text{32, 1, 77, 49408};
  TensorMap map = testing::random_vit_weights({kWidth, 1, kPatch, kGrid}, text, kEmbed);
  testing::WeightBuilder b(1);
  auto identity = [](int rows, int cols) {
    Tensor t{{rows, cols}, std::vector<float>(size_t{1} * rows * cols, 0.0f)};
    for (int i = 0; i < std::min(rows, cols); ++i) t.values[i * cols + i] = 1.0f;
    return t;
  };
  Tensor conv{{kWidth, 3, kPatch, kPatch}, std::vector<float>(kWidth * 3 * kPatch * kPatch, 0.0f)};
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < kPatch * kPatch; ++i) {
      conv.values[(c * 3 + c) * kPatch * kPatch + i] = 1.0f / (kPatch * kPatch);
    }
  }
  map.insert("visual.conv1.weight", conv);
  b.constant(map, "visual.class_embedding", {kWidth}, 0.0f);
  b.constant(map, "visual.positional_embedding", {kGrid * kGrid + 1, kWidth}, 0.0f);
  for (const std::string norm :
       {"visual.ln_pre", "visual.ln_post", "visual.transformer.resblocks.0.ln_1"}) {
    b.constant(map, norm + ".weight", {kWidth}, 1.0f);
    b.constant(map, norm + ".bias", {kWidth}, 0.0f);
  }
  Tensor in_proj{{3 * kWidth, kWidth}, std::vector<float>(3 * kWidth * kWidth, 0.0f)};
  for (int i = 0; i < kWidth; ++i) in_proj.values[(2 * kWidth + i) * kWidth + i] = 1.0f;
  map.insert("visual.transformer.resblocks.0.attn.in_proj_weight", in_proj);
  b.constant(map, "visual.transformer.resblocks.0.attn.in_proj_bias", {3 * kWidth}, 0.0f);
  map.insert("visual.transformer.resblocks.0.attn.out_proj.weight", identity(kWidth, kWidth));
  b.constant(map, "visual.transformer.resblocks.0.attn.out_proj.bias", {kWidth}, 0.0f);
  map.insert("visual.proj", identity(kWidth, kEmbed));
  // Text: zero blocks leave the embeddings untouched, ln_final maps every token to its bias e0.
  const TensorMap random = map;
  for (const auto& [name, tensor] : random.tensors()) {
    if (name.rfind("transformer.resblocks.", 0) == 0) b.constant(map, name, tensor.shape, 0.0f);
  }
  b.constant(map, "ln_final.weight", {text.width}, 0.0f);
  Tensor e0{{text.width}, std::vector<float>(text.width, 0.0f)};
  e0.values[0] = 1.0f;
  map.insert("ln_final.bias", e0);
  map.insert("text_projection", identity(text.width, kEmbed));
  return map;
}

std::shared_ptr<const ClipEncoder> encoder_from(const TensorMap& weights) {
  return std::make_shared<const ClipEncoder>(
      ClipModel(weights, {1, kTinyTextHeads}),
      ClipTokenizer::load(kClipDir + "bpe_simple_vocab_16e6.txt.gz"), 0);
}

std::shared_ptr<const ClipEncoder> tiny_encoder(const std::string& arch) {
  return std::make_shared<const ClipEncoder>(
      ClipEncoderOptions{kClipDir + "tiny/" + arch + ".safetensors",
                         kClipDir + "bpe_simple_vocab_16e6.txt.gz",
                         {1, kTinyTextHeads}});
}

// A gray 64 x 64 frame with a red 32 x 32 square at column 'u', row 'v'.
cv::Mat frame_with_red_square(int u, int v) {
  cv::Mat frame(64, 64, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(frame, cv::Rect(u, v, 32, 32), cv::Scalar(0, 0, 255), cv::FILLED);
  return frame;
}

TEST(ClipDetectorTest, FindsTheRedSquareWhereverItIs) {
  const ClipDetector detector(encoder_from(red_finding_weights()), {});
  for (const auto& [u, v] : {std::pair{32, 0}, std::pair{0, 32}, std::pair{16, 16}}) {
    const std::optional<Detection> detection =
        detector.detect(frame_with_red_square(u, v), "stove");
    ASSERT_TRUE(detection.has_value());
    EXPECT_NEAR(detection->u_min, u, 2) << u << "," << v;
    EXPECT_NEAR(detection->v_min, v, 2) << u << "," << v;
    EXPECT_NEAR(detection->u_max, u + 31, 2) << u << "," << v;
    EXPECT_NEAR(detection->v_max, v + 31, 2) << u << "," << v;
    EXPECT_GT(detection->score, 0.3);
    EXPECT_LE(detection->score, 1.0);
    EXPECT_EQ(detection->label, "stove");
  }
}

TEST(ClipDetectorTest, MapsTheBoxBackToANonSquareFrame) {
  // The whole frame is stretched to the tower's square input, so the box stretches back.
  const ClipDetector detector(encoder_from(red_finding_weights()), {});
  cv::Mat frame(64, 96, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(frame, cv::Rect(48, 0, 48, 32), cv::Scalar(0, 0, 255), cv::FILLED);
  const std::optional<Detection> detection = detector.detect(frame, "stove");
  ASSERT_TRUE(detection.has_value());
  EXPECT_NEAR(detection->u_min, 48, 3);
  EXPECT_NEAR(detection->u_max, 95, 3);
  EXPECT_NEAR(detection->v_min, 0, 2);
  EXPECT_NEAR(detection->v_max, 31, 2);
}

TEST(ClipDetectorTest, BoxIsTheLargestRegionAboveTheThreshold) {
  cv::Mat map(4, 4, CV_32F, cv::Scalar(0.1f));
  map.at<float>(0, 0) = 0.9f;  // One strong cell ...
  map.at<float>(3, 1) = 0.8f;  // ... loses to two joined ones.
  map.at<float>(3, 2) = 0.8f;
  const std::optional<Detection> box = similarity_to_box(map, cv::Size(40, 40), {});
  ASSERT_TRUE(box.has_value());
  EXPECT_NEAR(box->v_min, 30, 3);
  EXPECT_EQ(box->v_max, 39);
  EXPECT_NEAR(box->u_min, 10, 3);
  EXPECT_NEAR(box->u_max, 29, 3);
  EXPECT_GT(box->score, 0.5);
  ClipDetectorOptions strict;
  strict.min_peak_similarity = 0.95;
  EXPECT_FALSE(similarity_to_box(map, cv::Size(40, 40), strict).has_value());
}

// The score is the peak's similarity on the dense objective's sigmoid, so a mission's
// probability threshold (0.5) means the trained presence level (0.3), whatever the region's
// mean: a weak-but-present object scores above 0.5, an absent one below.
TEST(ClipDetectorTest, ScoreIsThePeaksCalibratedSimilarityNotTheRegionsMean) {
  cv::Mat map(4, 4, CV_32F, cv::Scalar(-0.2f));
  map.at<float>(1, 1) = 0.35f;  // Peak just above presence; the region's mean is far below.
  map.at<float>(1, 2) = 0.1f;
  const std::optional<Detection> present = similarity_to_box(map, cv::Size(40, 40), {});
  ASSERT_TRUE(present.has_value());
  EXPECT_NEAR(present->score, 1.0 / (1.0 + std::exp(-10.0 * (0.35 - 0.3))), 1e-6);
  EXPECT_GT(present->score, 0.5);
  map.at<float>(1, 1) = 0.25f;
  const std::optional<Detection> absent = similarity_to_box(map, cv::Size(40, 40), {});
  ASSERT_TRUE(absent.has_value());  // min_peak_similarity -1 returns every best region ...
  EXPECT_LT(absent->score, 0.5);    // ... but below the presence level it scores below 0.5.
  ClipDetectorOptions bad;
  bad.score_slope = 0.0;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(ClipDetectorTest, TinyModelsGiveDeterministicBoxesInsideTheFrame) {
  cv::Mat frame(224, 224, CV_8UC3);
  cv::randu(frame, cv::Scalar::all(0), cv::Scalar::all(255));
  for (const auto& [arch, grid] : {std::pair{"vit", 4}, std::pair{"resnet", 2}}) {
    const auto encoder = tiny_encoder(arch);
    const ClipDetector detector(encoder, {});
    const cv::Mat map = detector.similarity_map(frame, encoder->encode_text("a photo of a stove"));
    EXPECT_EQ(map.rows, grid) << arch;
    EXPECT_EQ(map.cols, grid) << arch;
    const std::optional<Detection> first = detector.detect(frame, "stove");
    const std::optional<Detection> second = detector.detect(frame, "stove");
    ASSERT_TRUE(first.has_value()) << arch;
    ASSERT_TRUE(second.has_value()) << arch;
    EXPECT_EQ(first->u_min, second->u_min);
    EXPECT_EQ(first->v_max, second->v_max);
    EXPECT_EQ(first->score, second->score);
    EXPECT_GE(first->u_min, 0);
    EXPECT_GE(first->v_min, 0);
    EXPECT_LT(first->u_max, 224);
    EXPECT_LT(first->v_max, 224);
    EXPECT_LE(first->u_min, first->u_max);
    EXPECT_LE(first->v_min, first->v_max);
  }
}

TEST(ClipDetectorTest, RejectsBadOptionsAndFrames) {
  const auto encoder = tiny_encoder("vit");
  ClipDetectorOptions options;
  options.relative_threshold = 1.0;
  EXPECT_THROW(ClipDetector(encoder, options), std::invalid_argument);
  options = {};
  options.prompt = "a photo";
  EXPECT_THROW(ClipDetector(encoder, options), std::invalid_argument);
  EXPECT_THROW(ClipDetector(nullptr, {}), std::invalid_argument);
  const ClipDetector detector(encoder, {});
  EXPECT_THROW(detector.detect(cv::Mat(), "stove"), std::invalid_argument);
  EXPECT_THROW(detector.detect(cv::Mat(8, 8, CV_8UC1), "stove"), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
