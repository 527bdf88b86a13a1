#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_VISION_TRANSFORMER_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_VISION_TRANSFORMER_H_

#include <Eigen/Core>
#include <vector>

#include "core/perception/clip/clip_config.h"
#include "core/perception/clip/clip_ops.h"
#include "core/perception/clip/clip_preprocess.h"
#include "core/perception/clip/clip_transformer.h"

namespace vlpg {

// CLIP's ViT image tower: patch convolution, class token, ln_pre, transformer, ln_post of the
// class token, projection into the joint space.
class ClipVisionTransformer {
 public:
  ClipVisionTransformer(const TensorMap& weights, const ClipConfig& config, SimdLevel simd);

  // The unnormalised embedding of 'image' (config resolution, CLIP-normalised CHW).
  Eigen::VectorXf encode(const ClipImage& image, ClipThreadPool& pool) const;
  // encode() of each of 'images', their tokens stacked so that each GEMM runs all frames at once.
  std::vector<Eigen::VectorXf> encode(const std::vector<ClipImage>& images,
                                      ClipThreadPool& pool) const;
  // MaskCLIP dense features: per patch (row-major over the grid), the last block's value path,
  // ln_post and the projection. Returns grid*grid x embed_dim.
  RowMatrix dense_features(const ClipImage& image, ClipThreadPool& pool) const;
  // Patches per side.
  int grid() const { return grid_; }

 private:
  // Tokens (class token first) after the patch embedding, positions and ln_pre.
  RowMatrix embed(const ClipImage& image, ClipThreadPool& pool) const;

  int resolution_;
  int patch_;
  int grid_;
  Linear conv1_;  // width x 3*patch*patch, no bias.
  Eigen::RowVectorXf class_embedding_;
  RowMatrix positional_embedding_;  // 1 + grid*grid x width.
  LayerNorm ln_pre_;
  ClipTransformer transformer_;
  LayerNorm ln_post_;
  Linear proj_;  // embed_dim x width: visual.proj transposed, no bias.
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_VISION_TRANSFORMER_H_
