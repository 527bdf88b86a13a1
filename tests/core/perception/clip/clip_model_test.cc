#include "core/perception/clip/clip_model.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vlpg {
namespace {

const std::string kTinyDir = std::string(VLPG_SHARED_DIR) + "/clip/tiny/";
constexpr int kTinyTextHeads = 2;  // transformer_heads in the tiny references' config.

nlohmann::json read_reference(const std::string& arch) {
  std::ifstream file(kTinyDir + arch + "_reference.json");
  return nlohmann::json::parse(file);
}

ClipImage image_from(const nlohmann::json& chw) {
  ClipImage image;
  image.resolution = static_cast<int>(chw[0].size());
  for (const auto& channel : chw) {
    for (const auto& row : channel) {
      for (const auto& value : row) image.chw.push_back(value.get<float>());
    }
  }
  return image;
}

float max_abs_error(const Eigen::VectorXf& actual, const nlohmann::json& expected) {
  EXPECT_EQ(actual.size(), static_cast<Eigen::Index>(expected.size()));
  float error = 0.0f;
  for (Eigen::Index i = 0; i < actual.size(); ++i) {
    error = std::max(error, std::abs(actual[i] - expected[i].get<float>()));
  }
  return error;
}

class ClipModelReferenceTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ClipModelReferenceTest, InfersTheReferenceConfig) {
  const nlohmann::json reference = read_reference(GetParam());
  const nlohmann::json& expected = reference["config"];
  const ClipModel model =
      ClipModel::load(kTinyDir + GetParam() + ".safetensors", {1, kTinyTextHeads});
  const ClipConfig& config = model.config();
  EXPECT_EQ(config.vision_is_vit, GetParam() == "vit");
  EXPECT_EQ(config.arch(), GetParam());
  EXPECT_EQ(config.embed_dim, expected["embed_dim"].get<int>());
  EXPECT_EQ(config.image_resolution, expected["image_resolution"].get<int>());
  EXPECT_EQ(config.vision_width, expected["vision_width"].get<int>());
  if (config.vision_is_vit) {
    EXPECT_EQ(config.vision_layers, expected["vision_layers"].get<int>());
    EXPECT_EQ(config.vision_patch_size, expected["vision_patch_size"].get<int>());
  } else {
    for (int stage = 0; stage < 4; ++stage) {
      EXPECT_EQ(config.resnet_layers[stage], expected["vision_layers"][stage].get<int>());
    }
  }
  EXPECT_EQ(config.context_length, expected["context_length"].get<int>());
  EXPECT_EQ(config.vocab_size, expected["vocab_size"].get<int>());
  EXPECT_EQ(config.transformer_width, expected["transformer_width"].get<int>());
  EXPECT_EQ(config.transformer_heads, expected["transformer_heads"].get<int>());
  EXPECT_EQ(config.transformer_layers, expected["transformer_layers"].get<int>());
  EXPECT_FLOAT_EQ(model.logit_scale(), 100.0f);
}

TEST_P(ClipModelReferenceTest, ReproducesFeaturesAndLogits) {
  const nlohmann::json reference = read_reference(GetParam());
  const float tolerance = reference["tolerance"].get<float>();
  for (const int threads : {1, 2}) {
    const ClipModel model =
        ClipModel::load(kTinyDir + GetParam() + ".safetensors", {threads, kTinyTextHeads});
    std::vector<Eigen::VectorXf> images, texts;
    float image_error = 0.0f, text_error = 0.0f, logit_error = 0.0f;
    for (size_t i = 0; i < reference["images_nchw"].size(); ++i) {
      images.push_back(model.encode_image(image_from(reference["images_nchw"][i])));
      image_error =
          std::max(image_error, max_abs_error(images.back(), reference["image_features"][i]));
    }
    for (size_t t = 0; t < reference["tokens"].size(); ++t) {
      texts.push_back(model.encode_text(reference["tokens"][t].get<std::vector<int>>()));
      text_error = std::max(text_error, max_abs_error(texts.back(), reference["text_features"][t]));
    }
    for (size_t i = 0; i < images.size(); ++i) {
      for (size_t t = 0; t < texts.size(); ++t) {
        const float logit = model.logit_scale() * images[i].normalized().dot(texts[t].normalized());
        logit_error = std::max(logit_error,
                               std::abs(logit - reference["logits_per_image"][i][t].get<float>()));
      }
    }
    std::cout << GetParam() << " threads=" << threads << " max abs error: image " << image_error
              << ", text " << text_error << ", logits " << logit_error << "\n";
    EXPECT_LE(image_error, tolerance);
    EXPECT_LE(text_error, tolerance);
    EXPECT_LE(logit_error, tolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(TinyModels, ClipModelReferenceTest, ::testing::Values("vit", "resnet"));

// Every kernel variant this CPU can run (CI's may pick only one by itself) gives the scalar
// kernels' embeddings and dense features on the same inputs.
TEST_P(ClipModelReferenceTest, EveryKernelVariantAgrees) {
  const nlohmann::json reference = read_reference(GetParam());
  const std::string path = kTinyDir + GetParam() + ".safetensors";
  ClipModelOptions options{1, kTinyTextHeads};
  options.simd = SimdLevel::kScalar;
  const ClipModel scalar = ClipModel::load(path, options);
  const ClipImage image = image_from(reference["images_nchw"][0]);
  const std::vector<int> tokens = reference["tokens"][0].get<std::vector<int>>();
  int variants = 0;
  for (const SimdLevel level : {SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    options.simd = level;
    const ClipModel model = ClipModel::load(path, options);
    EXPECT_EQ(model.simd_level(), level);
    EXPECT_LE((model.encode_image(image) - scalar.encode_image(image)).cwiseAbs().maxCoeff(), 1e-5f)
        << simd_level_name(level);
    EXPECT_LE((model.encode_text(tokens) - scalar.encode_text(tokens)).cwiseAbs().maxCoeff(), 1e-5f)
        << simd_level_name(level);
    EXPECT_LE((model.dense_features(image) - scalar.dense_features(image)).cwiseAbs().maxCoeff(),
              1e-5f)
        << simd_level_name(level);
    ++variants;
  }
  std::cout << GetParam() << ": " << variants << " SIMD variants checked against scalar\n";
}

// VLPG_SIMD forces a level when the options leave it to kAuto, and a name the CPU cannot run (or
// no level's name at all) is refused at load.
TEST(ClipModelTest, TheEnvironmentForcesAKernelVariant) {
  const std::string path = kTinyDir + "vit.safetensors";
  ::setenv("VLPG_SIMD", "scalar", 1);
  EXPECT_EQ(ClipModel::load(path, {1, kTinyTextHeads}).simd_level(), SimdLevel::kScalar);
  ::setenv("VLPG_SIMD", "sse9", 1);
  EXPECT_THROW(ClipModel::load(path, {1, kTinyTextHeads}), std::invalid_argument);
  for (const SimdLevel level : {SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    ::setenv("VLPG_SIMD", simd_level_name(level), 1);
    if (simd_level_supported(level)) {
      EXPECT_EQ(ClipModel::load(path, {1, kTinyTextHeads}).simd_level(), level);
    } else {
      EXPECT_THROW(ClipModel::load(path, {1, kTinyTextHeads}), std::invalid_argument);
    }
  }
  ::unsetenv("VLPG_SIMD");
  EXPECT_EQ(ClipModel::load(path, {1, kTinyTextHeads}).simd_level(), best_simd_level());
}

// References from server/tools/make_clip_test_references.py (PyTorch): BatchNorm running stats
// and affine weights, LayerNorm weights and attention biases all far from their trivial values,
// so that folding the BatchNorm and every bias is checked, on every kernel this CPU runs.
const std::string kDataDir = std::string(VLPG_SOURCE_DIR) + "/tests/core/perception/clip/data/";

class ClipModelNonTrivialReferenceTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ClipModelNonTrivialReferenceTest, TheReferenceWeightsAreNotTrivial) {
  const TensorMap weights = read_safetensors(kDataDir + GetParam() + ".safetensors");
  const auto spread = [&](const std::string& name, float trivial) {
    float most = 0.0f;
    for (const float v : weights.at(name).values) most = std::max(most, std::abs(v - trivial));
    return most;
  };
  if (GetParam() == "tiny_resnet") {
    EXPECT_GT(spread("visual.layer1.0.bn2.running_mean", 0.0f), 0.05f);
    EXPECT_GT(spread("visual.layer1.0.bn2.running_var", 1.0f), 0.3f);
    EXPECT_GT(spread("visual.bn1.weight", 1.0f), 0.3f);
    EXPECT_GT(spread("visual.attnpool.k_proj.bias", 0.0f), 0.01f);
  } else {
    EXPECT_GT(spread("visual.transformer.resblocks.0.ln_1.weight", 1.0f), 0.3f);
    EXPECT_GT(spread("visual.transformer.resblocks.0.attn.in_proj_bias", 0.0f), 0.01f);
    EXPECT_GT(spread("visual.transformer.resblocks.1.attn.out_proj.bias", 0.0f), 0.01f);
  }
  EXPECT_GT(spread("ln_final.bias", 0.0f), 0.1f);
}

TEST_P(ClipModelNonTrivialReferenceTest, ReproducesPyTorchOnEveryKernel) {
  std::ifstream file(kDataDir + GetParam() + "_reference.json");
  const nlohmann::json reference = nlohmann::json::parse(file);
  const float tolerance = reference["tolerance"].get<float>();
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    for (const int threads : {1, 2}) {
      ClipModelOptions options{threads, kTinyTextHeads};
      options.simd = level;
      const ClipModel model = ClipModel::load(kDataDir + GetParam() + ".safetensors", options);
      float image = 0.0f, text = 0.0f, dense = 0.0f, logits = 0.0f;
      std::vector<Eigen::VectorXf> images;
      for (size_t i = 0; i < reference["images_nchw"].size(); ++i) {
        const ClipImage input = image_from(reference["images_nchw"][i]);
        images.push_back(model.encode_image(input));
        image = std::max(image, max_abs_error(images.back(), reference["image_features"][i]));
        const RowMatrix features = model.dense_features(input);
        const nlohmann::json& expected = reference["dense_features"][i];
        ASSERT_EQ(features.rows(), static_cast<Eigen::Index>(expected.size()));
        for (Eigen::Index r = 0; r < features.rows(); ++r) {
          dense = std::max(dense, max_abs_error(features.row(r).transpose(), expected[r]));
        }
      }
      for (size_t t = 0; t < reference["tokens"].size(); ++t) {
        const Eigen::VectorXf features =
            model.encode_text(reference["tokens"][t].get<std::vector<int>>());
        text = std::max(text, max_abs_error(features, reference["text_features"][t]));
        for (size_t i = 0; i < images.size(); ++i) {
          const float logit = 100.0f * images[i].normalized().dot(features.normalized());
          logits =
              std::max(logits, std::abs(logit - reference["logits_per_image"][i][t].get<float>()));
        }
      }
      std::cout << GetParam() << " " << simd_level_name(level) << " threads=" << threads
                << " max abs error: image " << image << ", text " << text << ", dense " << dense
                << ", logits " << logits << " (tolerance " << tolerance << ")\n";
      EXPECT_LE(image, tolerance);
      EXPECT_LE(text, tolerance);
      EXPECT_LE(dense, tolerance);
      EXPECT_LE(logits, 1e-3f);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(NonTrivialModels, ClipModelNonTrivialReferenceTest,
                         ::testing::Values("tiny_vit", "tiny_resnet"));

TEST(ClipModelTest, TextWidthWithoutWholeHeadsIsRejected) {
  // The tiny text width 32 gives 32 / 64 = 0 heads by build_model's rule.
  EXPECT_THROW(ClipModel::load(kTinyDir + "vit.safetensors", {1, 0}), ClipConfigError);
  EXPECT_THROW(ClipModel::load(kTinyDir + "vit.safetensors", {1, 3}), ClipConfigError);
}

TEST(ClipModelTest, RejectsBadOptionsAndInputs) {
  EXPECT_THROW(ClipModel::load(kTinyDir + "vit.safetensors", {0, kTinyTextHeads}),
               std::invalid_argument);
  const ClipModel model = ClipModel::load(kTinyDir + "vit.safetensors", {1, kTinyTextHeads});
  EXPECT_THROW(model.encode_image(ClipImage{16, std::vector<float>(3 * 16 * 16)}),
               std::invalid_argument);
  EXPECT_THROW(model.encode_text({49406, 49407}), std::invalid_argument);
  std::vector<int> tokens(77, 0);
  tokens[0] = 49406;
  tokens[1] = 49408;  // Outside the vocabulary.
  EXPECT_THROW(model.encode_text(tokens), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg
