#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_MODEL_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_MODEL_H_

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/perception/clip/clip_config.h"
#include "core/perception/clip/clip_modified_resnet.h"
#include "core/perception/clip/clip_preprocess.h"
#include "core/perception/clip/clip_text_transformer.h"
#include "core/perception/clip/clip_vision_transformer.h"
#include "core/perception/clip/safetensors.h"

namespace vlpg {

struct ClipModelOptions {
  // Threads per forward pass (GEMM columns and attention heads), started once with the model;
  // >= 1.
  int num_threads = 1;
  int text_heads = 0;  // Text attention heads; 0 infers transformer_width / 64 as build_model.
  // The kernels' instruction set; kAuto: the VLPG_SIMD environment variable (scalar, avx2 or
  // avx512) if set, else the best this CPU has. A level the CPU lacks is refused at load.
  SimdLevel simd = SimdLevel::kAuto;

  // Throws std::invalid_argument naming the first field out of its range.
  void validate() const;
};

// CLIP's forward pass (openai/CLIP model.py semantics, float32): a ViT or modified-ResNet image
// tower and the text tower, the architecture inferred from the weights. Immutable after
// construction; safe to call concurrently (a pass that finds the threads busy with another runs
// on its calling thread alone). Copies share the weights and the thread pool.
class ClipModel {
 public:
  // Builds the model from state-dict tensors 'weights'. Throws ClipConfigError,
  // SafetensorsError, or std::invalid_argument on bad 'options'.
  ClipModel(const TensorMap& weights, const ClipModelOptions& options);
  // Reads the .safetensors file at 'path' and builds the model from it.
  static ClipModel load(const std::filesystem::path& path, const ClipModelOptions& options);

  // encode_image of the reference: unnormalised, length embed_dim. Throws std::invalid_argument
  // when 'image' is not of config().image_resolution.
  Eigen::VectorXf encode_image(const ClipImage& image) const;
  // encode_image of each of 'images': a ViT runs all frames' tokens through each GEMM at once (one
  // pass over the weights for N frames), a ResNet one frame after another. Throws as encode_image.
  std::vector<Eigen::VectorXf> encode_images(const std::vector<ClipImage>& images) const;
  // encode_text of the reference for 'tokens' (context_length ids, start..end, zero-padded):
  // unnormalised, length embed_dim. Throws std::invalid_argument on bad tokens.
  Eigen::VectorXf encode_text(const std::vector<int>& tokens) const;
  // MaskCLIP dense features of 'image' in the joint space (unnormalised), one row per cell of a
  // dense_grid() x dense_grid() grid, row-major.
  RowMatrix dense_features(const ClipImage& image) const;
  int dense_grid() const;

  // exp(logit_scale): the factor on cosine similarities in logits_per_image.
  float logit_scale() const { return logit_scale_; }
  const ClipConfig& config() const { return config_; }
  // The instruction set the kernels run (resolved: never kAuto).
  SimdLevel simd_level() const { return simd_; }

 private:
  void check_image(const ClipImage& image) const;

  ClipModelOptions options_;
  std::shared_ptr<ClipThreadPool> pool_;  // options_.num_threads threads, with the caller.
  SimdLevel simd_;
  ClipConfig config_;
  std::optional<ClipVisionTransformer> vit_;
  std::optional<ClipModifiedResNet> resnet_;
  ClipTextTransformer text_;
  float logit_scale_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_MODEL_H_
