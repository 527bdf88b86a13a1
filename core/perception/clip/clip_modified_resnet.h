#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_MODIFIED_RESNET_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_MODIFIED_RESNET_H_

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/perception/clip/clip_config.h"
#include "core/perception/clip/clip_conv.h"
#include "core/perception/clip/clip_preprocess.h"

namespace vlpg {

// CLIP's modified ResNet image tower: a three-convolution stem with average pooling, Bottleneck
// stages that downsample by average pooling (anti-aliased), and an attention-pooling head.
class ClipModifiedResNet {
 public:
  ClipModifiedResNet(const TensorMap& weights, const ClipConfig& config, SimdLevel simd);

  // The unnormalised embedding of 'image' (config resolution, CLIP-normalised CHW).
  Eigen::VectorXf encode(const ClipImage& image, ClipThreadPool& pool) const;
  // MaskCLIP dense features: the attention pool's value and output projections applied to each
  // final-stage pixel. Returns grid*grid x embed_dim, row-major over the grid.
  RowMatrix dense_features(const ClipImage& image, ClipThreadPool& pool) const;
  // Final-stage pixels per side (resolution / 32).
  int grid() const { return grid_; }

 private:
  struct Bottleneck {
    Conv2d conv1;  // 1x1.
    Conv2d conv2;  // 3x3, padding 1.
    Conv2d conv3;  // 1x1, to 4 x planes.
    int stride = 1;
    std::optional<Conv2d> downsample;  // After average pooling by 'stride'.
  };

  FeatureMap features(const ClipImage& image, ClipThreadPool& pool) const;
  FeatureMap forward(const Bottleneck& block, FeatureMap x, ClipThreadPool& pool) const;

  int grid_;
  int heads_;
  std::vector<Conv2d> stem_;  // conv1 (stride 2), conv2, conv3, each with BN and ReLU.
  std::vector<Bottleneck> blocks_;
  RowMatrix positional_embedding_;  // 1 + grid*grid x 32 width.
  Linear q_proj_, k_proj_, v_proj_, c_proj_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_MODIFIED_RESNET_H_
