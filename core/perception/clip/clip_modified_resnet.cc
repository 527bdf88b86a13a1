#include "core/perception/clip/clip_modified_resnet.h"

#include <cassert>
#include <string>
#include <utility>

namespace vlpg {
namespace {

constexpr int kExpansion = 4;  // Bottleneck output channels per plane, as in ResNet.

}  // namespace

ClipModifiedResNet::ClipModifiedResNet(const TensorMap& weights, const ClipConfig& config,
                                       SimdLevel simd)
    : grid_(config.image_resolution / 32), heads_(config.vision_heads) {
  const int width = config.vision_width;
  // The 3x3 stride-1 convolutions run in Winograd form where their image is large enough.
  const int stem_side = config.image_resolution / 2;
  stem_.push_back(load_conv_bn(weights, "visual.conv1", "visual.bn1", 3, width / 2, 3, 2, 1, simd));
  stem_.push_back(load_conv_bn(weights, "visual.conv2", "visual.bn2", width / 2, width / 2, 3, 1, 1,
                               simd, stem_side >= kWinogradMinSide));
  stem_.push_back(load_conv_bn(weights, "visual.conv3", "visual.bn3", width / 2, width, 3, 1, 1,
                               simd, stem_side >= kWinogradMinSide));
  int inplanes = width;
  int side = stem_side / 2;  // Of each Bottleneck's input (and its conv2, which pools after).
  for (int stage = 0; stage < 4; ++stage) {
    const int planes = width << stage;
    for (int i = 0; i < config.resnet_layers[stage]; ++i) {
      const std::string p = "visual.layer" + std::to_string(stage + 1) + "." + std::to_string(i);
      Bottleneck block{
          load_conv_bn(weights, p + ".conv1", p + ".bn1", inplanes, planes, 1, 1, 0, simd),
          load_conv_bn(weights, p + ".conv2", p + ".bn2", planes, planes, 3, 1, 1, simd,
                       side >= kWinogradMinSide),
          load_conv_bn(weights, p + ".conv3", p + ".bn3", planes, planes * kExpansion, 1, 1, 0,
                       simd),
          (stage > 0 && i == 0) ? 2 : 1, std::nullopt};
      if (block.stride > 1 || inplanes != planes * kExpansion) {
        block.downsample = load_conv_bn(weights, p + ".downsample.0", p + ".downsample.1", inplanes,
                                        planes * kExpansion, 1, 1, 0, simd);
      }
      side /= block.stride;
      blocks_.push_back(std::move(block));
      inplanes = planes * kExpansion;
    }
  }
  const int embed = width * 32;
  positional_embedding_ =
      load_matrix(weights, "visual.attnpool.positional_embedding", 1 + grid_ * grid_, embed);
  q_proj_ = load_linear(weights, "visual.attnpool.q_proj", embed, embed, simd);
  k_proj_ = load_linear(weights, "visual.attnpool.k_proj", embed, embed, simd);
  v_proj_ = load_linear(weights, "visual.attnpool.v_proj", embed, embed, simd);
  c_proj_ = load_linear(weights, "visual.attnpool.c_proj", embed, config.embed_dim, simd);
}

FeatureMap ClipModifiedResNet::forward(const Bottleneck& block, FeatureMap x,
                                       ClipThreadPool& pool) const {
  FeatureMap out = apply(block.conv1, x, pool, true);
  out = apply(block.conv2, out, pool, true);
  if (block.stride > 1) out = average_pool(out, block.stride);
  // An identity shortcut is 'x' itself, moved (a copy cost 16 MB of memory traffic a pass).
  FeatureMap shortcut = !block.downsample ? std::move(x)
                        : block.stride > 1
                            ? apply(*block.downsample, average_pool(x, block.stride), pool)
                            : apply(*block.downsample, x, pool);
  return apply_residual_relu(block.conv3, out, std::move(shortcut), pool);
}

FeatureMap ClipModifiedResNet::features(const ClipImage& image, ClipThreadPool& pool) const {
  const int side = image.resolution;
  FeatureMap x{side, side, RowMatrix(side * side, 3)};
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < side * side; ++i)
      x.pixels(i, c) = image.chw[static_cast<size_t>(c) * side * side + i];
  }
  for (const Conv2d& conv : stem_) x = apply(conv, x, pool, true);
  x = average_pool(x, 2);
  for (const Bottleneck& block : blocks_) x = forward(block, std::move(x), pool);
  assert(x.height == grid_ && x.width == grid_);
  return x;
}

Eigen::VectorXf ClipModifiedResNet::encode(const ClipImage& image, ClipThreadPool& pool) const {
  const FeatureMap x = features(image, pool);
  RowMatrix tokens(1 + grid_ * grid_, x.pixels.cols());
  tokens.row(0) = x.pixels.colwise().mean();
  tokens.bottomRows(grid_ * grid_) = x.pixels;
  tokens += positional_embedding_;
  const RowMatrix query = apply(q_proj_, tokens.topRows(1), pool);
  const RowMatrix pooled =
      multi_head_attention(query, apply(k_proj_, tokens, pool), apply(v_proj_, tokens, pool),
                           heads_, false, pool, q_proj_.weight.level());
  return apply(c_proj_, pooled, pool).transpose();
}

RowMatrix ClipModifiedResNet::dense_features(const ClipImage& image, ClipThreadPool& pool) const {
  const FeatureMap x = features(image, pool);
  return apply(c_proj_, apply(v_proj_, x.pixels, pool), pool);
}

}  // namespace vlpg
