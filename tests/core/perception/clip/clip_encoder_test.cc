#include "core/perception/clip/clip_encoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <regex>
#include <string>

#define XXH_INLINE_ALL  // The test computes the reference hash with the same header.
#include <xxhash.h>

namespace vlpg {
namespace {

const std::string kClipDir = std::string(VLPG_SHARED_DIR) + "/clip/";
constexpr int kTinyTextHeads = 2;  // transformer_heads in the tiny references' config.

ClipEncoderOptions tiny_options(const std::string& arch) {
  return ClipEncoderOptions{kClipDir + "tiny/" + arch + ".safetensors",
                            kClipDir + "bpe_simple_vocab_16e6.txt.gz",
                            {1, kTinyTextHeads}};
}

float norm(const std::vector<float>& v) {
  double sum = 0.0;
  for (const float x : v) sum += double{x} * x;
  return static_cast<float>(std::sqrt(sum));
}

cv::Mat test_frame() {
  cv::Mat frame(48, 64, CV_8UC3);
  cv::randu(frame, cv::Scalar::all(0), cv::Scalar::all(255));
  return frame;
}

TEST(ClipEncoderTest, IdNamesTheArchitectureAndTheWeights) {
  const ClipEncoder vit(tiny_options("vit"));
  const ClipEncoder resnet(tiny_options("resnet"));
  EXPECT_TRUE(std::regex_match(vit.id(), std::regex("clip:vit:xxh3-[0-9a-f]{16}"))) << vit.id();
  EXPECT_TRUE(std::regex_match(resnet.id(), std::regex("clip:resnet:xxh3-[0-9a-f]{16}")))
      << resnet.id();
  EXPECT_EQ(vit.id(), clip_encoder_id("vit", xxh3_file_hash(tiny_options("vit").weights)));
  EXPECT_EQ(vit.id(), ClipEncoder(tiny_options("vit")).id());
  EXPECT_EQ(vit.dim(), 32);
}

TEST(ClipEncoderTest, TextEmbeddingIsTheNormalisedReference) {
  std::ifstream file(kClipDir + "tiny/vit_reference.json");
  const nlohmann::json reference = nlohmann::json::parse(file);
  const ClipEncoder encoder(tiny_options("vit"));
  for (size_t t = 0; t < reference["texts"].size(); ++t) {
    const std::vector<float> embedding =
        encoder.encode_text(reference["texts"][t].get<std::string>());
    const std::vector<float> expected = reference["text_features"][t].get<std::vector<float>>();
    ASSERT_EQ(embedding.size(), expected.size());
    EXPECT_NEAR(norm(embedding), 1.0f, 1e-5f);
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_NEAR(embedding[i], expected[i] / norm(expected), 1e-5f) << "text " << t;
    }
  }
}

TEST(ClipEncoderTest, ImageEmbeddingIsAUnitVectorAndDeterministic) {
  for (const std::string arch : {"vit", "resnet"}) {
    const ClipEncoder encoder(tiny_options(arch));
    const cv::Mat frame = test_frame();
    const std::vector<float> embedding = encoder.encode_image(frame);
    ASSERT_EQ(static_cast<int>(embedding.size()), encoder.dim());
    EXPECT_NEAR(norm(embedding), 1.0f, 1e-5f);
    EXPECT_EQ(embedding, encoder.encode_image(frame));
    const Eigen::VectorXf raw = encoder.model().encode_image(
        clip_preprocess(frame, encoder.model().config().image_resolution));
    for (size_t i = 0; i < embedding.size(); ++i) {
      EXPECT_NEAR(embedding[i], raw[i] / raw.norm(), 1e-6f);
    }
  }
}

TEST(ClipEncoderTest, RepeatedPromptsComeFromTheCache) {
  const ClipEncoder encoder(tiny_options("vit"));
  const std::vector<float> first = encoder.encode_text("a photo of a stove.");
  EXPECT_EQ(encoder.text_cache().hits(), 0u);
  EXPECT_EQ(encoder.encode_text("a photo of a stove."), first);
  EXPECT_EQ(encoder.text_cache().hits(), 1u);
  ClipEncoderOptions uncached = tiny_options("vit");
  uncached.text_cache_entries = 0;
  const ClipEncoder plain(uncached);
  EXPECT_EQ(plain.encode_text("a photo of a stove."), first);
  EXPECT_EQ(plain.text_cache().size(), 0u);
  uncached.text_cache_entries = -1;
  EXPECT_THROW(ClipEncoder{uncached}, std::invalid_argument);
}

TEST(ClipEncoderTest, BatchedImagesMatchOneAtATime) {
  for (const std::string arch : {"vit", "resnet"}) {
    const ClipEncoder encoder(tiny_options(arch));
    std::vector<cv::Mat> frames;
    for (int i = 0; i < 3; ++i) frames.push_back(test_frame());
    const std::vector<std::vector<float>> batched = encoder.encode_images(frames);
    ASSERT_EQ(batched.size(), frames.size());
    for (size_t i = 0; i < frames.size(); ++i) {
      const std::vector<float> single = encoder.encode_image(frames[i]);
      ASSERT_EQ(batched[i].size(), single.size());
      for (size_t j = 0; j < single.size(); ++j) {
        EXPECT_NEAR(batched[i][j], single[j], 1e-5f) << arch << " frame " << i << " value " << j;
      }
    }
  }
}

TEST(ClipEncoderTest, RejectsMissingFiles) {
  ClipEncoderOptions options = tiny_options("vit");
  options.vocab = kClipDir + "absent.txt.gz";
  EXPECT_THROW(ClipEncoder{options}, ClipTokenizerError);
  options = tiny_options("vit");
  options.weights = kClipDir + "absent.safetensors";
  EXPECT_THROW(ClipEncoder{options}, SafetensorsError);
}

TEST(Xxh3FileHashTest, MatchesTheXxh3TestVectorAndHashesAcrossChunks) {
  const std::string path = ::testing::TempDir() + "/xxh3_input";
  std::ofstream(path, std::ios::binary) << "";
  EXPECT_EQ(xxh3_file_hash(path), 0x2d06800538d394c2ull);  // XXH3_64bits of no bytes, seed 0.
  // 3.5 MiB read in 1 MiB chunks hashes as the whole buffer at once.
  std::string bytes(7 << 19, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 2654435761u >> 24);
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(xxh3_file_hash(path), XXH3_64bits(bytes.data(), bytes.size()));
  EXPECT_THROW(xxh3_file_hash(::testing::TempDir() + "/absent"), std::runtime_error);
  EXPECT_EQ(clip_encoder_id("vit", 0x2d06800538d394c2ull), "clip:vit:xxh3-2d06800538d394c2");
}

TEST(Fnv1aFileHashTest, MatchesTheFnv1aTestVectors) {
  const std::string path = ::testing::TempDir() + "/fnv1a_input";
  std::ofstream(path, std::ios::binary) << "";
  EXPECT_EQ(fnv1a_file_hash(path), 0xcbf29ce484222325ull);
  std::ofstream(path, std::ios::binary) << "a";
  EXPECT_EQ(fnv1a_file_hash(path), 0xaf63dc4c8601ec8cull);
  EXPECT_THROW(fnv1a_file_hash(::testing::TempDir() + "/absent"), std::runtime_error);
}

}  // namespace
}  // namespace vlpg
