#include "core/perception/clip/clip_vision_transformer.h"

#include <algorithm>
#include <cassert>

namespace vlpg {

ClipVisionTransformer::ClipVisionTransformer(const TensorMap& weights, const ClipConfig& config,
                                             SimdLevel simd)
    : resolution_(config.image_resolution),
      patch_(config.vision_patch_size),
      grid_(config.image_resolution / config.vision_patch_size),
      conv1_{load_packed(weights, "visual.conv1.weight", config.vision_width, 3 * patch_ * patch_,
                         simd),
             {}},
      class_embedding_(load_vector(weights, "visual.class_embedding", config.vision_width)),
      positional_embedding_(load_matrix(weights, "visual.positional_embedding", 1 + grid_ * grid_,
                                        config.vision_width)),
      ln_pre_(load_layer_norm(weights, "visual.ln_pre", config.vision_width)),
      transformer_(weights, "visual.transformer.", config.vision_width, config.vision_layers,
                   config.vision_heads, simd),
      ln_post_(load_layer_norm(weights, "visual.ln_post", config.vision_width)),
      proj_{load_packed(weights, "visual.proj", config.vision_width, config.embed_dim, simd, true),
            {}} {}

RowMatrix ClipVisionTransformer::embed(const ClipImage& image, ClipThreadPool& pool) const {
  assert(image.resolution == resolution_);
  // One row per patch, columns ordered (channel, y, x) as conv1's weight.
  RowMatrix patches(grid_ * grid_, 3 * patch_ * patch_);
  for (int gy = 0; gy < grid_; ++gy) {
    for (int gx = 0; gx < grid_; ++gx) {
      float* row = patches.row(gy * grid_ + gx).data();
      for (int c = 0; c < 3; ++c) {
        for (int y = 0; y < patch_; ++y) {
          const float* src =
              &image.chw[(static_cast<size_t>(c) * resolution_ + gy * patch_ + y) * resolution_ +
                         gx * patch_];
          std::copy(src, src + patch_, row + (c * patch_ + y) * patch_);
        }
      }
    }
  }
  RowMatrix tokens(1 + grid_ * grid_, class_embedding_.size());
  tokens.row(0) = class_embedding_;
  tokens.bottomRows(grid_ * grid_) = apply(conv1_, patches, pool);
  tokens += positional_embedding_;
  return apply(ln_pre_, tokens);
}

Eigen::VectorXf ClipVisionTransformer::encode(const ClipImage& image, ClipThreadPool& pool) const {
  const RowMatrix tokens = transformer_.forward(embed(image, pool), false, pool);
  const RowMatrix class_token = apply(ln_post_, tokens.topRows(1));
  return apply(proj_, class_token, pool).transpose();
}

std::vector<Eigen::VectorXf> ClipVisionTransformer::encode(const std::vector<ClipImage>& images,
                                                           ClipThreadPool& pool) const {
  const int length = 1 + grid_ * grid_;
  RowMatrix tokens(length * static_cast<int>(images.size()), class_embedding_.size());
  for (size_t i = 0; i < images.size(); ++i) {
    tokens.middleRows(static_cast<Eigen::Index>(i) * length, length) = embed(images[i], pool);
  }
  tokens = transformer_.forward(std::move(tokens), false, pool, transformer_.layers(), length);
  RowMatrix class_tokens(images.size(), tokens.cols());
  for (size_t i = 0; i < images.size(); ++i) {
    class_tokens.row(static_cast<Eigen::Index>(i)) =
        tokens.row(static_cast<Eigen::Index>(i) * length);
  }
  const RowMatrix embeddings = apply(proj_, apply(ln_post_, class_tokens), pool);
  std::vector<Eigen::VectorXf> result;
  for (Eigen::Index i = 0; i < embeddings.rows(); ++i)
    result.push_back(embeddings.row(i).transpose());
  return result;
}

RowMatrix ClipVisionTransformer::dense_features(const ClipImage& image,
                                                ClipThreadPool& pool) const {
  const int last = transformer_.layers() - 1;
  const RowMatrix tokens = transformer_.forward(embed(image, pool), false, pool, last);
  const RowMatrix values = transformer_.value_path(tokens.bottomRows(grid_ * grid_), last, pool);
  return apply(proj_, apply(ln_post_, values), pool);
}

}  // namespace vlpg
