#include "core/perception/clip/clip_model.h"

#include <stdexcept>
#include <string>

#include "core/options/option_checks.h"

namespace vlpg {

void ClipModelOptions::validate() const {
  const OptionChecks checks("ClipModelOptions");
  checks.require(num_threads >= 1, "num_threads", num_threads, ">= 1");
  checks.require(text_heads >= 0, "text_heads", text_heads, ">= 0");
}

ClipModel::ClipModel(const TensorMap& weights, const ClipModelOptions& options)
    : options_(validated(options)),
      pool_(std::make_shared<ClipThreadPool>(options_.num_threads)),
      simd_(resolve_clip_simd_level(options.simd)),
      config_(infer_clip_config(weights, options.text_heads)),
      text_(weights, config_, simd_),
      logit_scale_(std::exp(weights.at("logit_scale", {}).values[0])) {
  if (config_.vision_is_vit) {
    vit_.emplace(weights, config_, simd_);
  } else {
    resnet_.emplace(weights, config_, simd_);
  }
}

ClipModel ClipModel::load(const std::filesystem::path& path, const ClipModelOptions& options) {
  return ClipModel(read_safetensors(path), options);
}

void ClipModel::check_image(const ClipImage& image) const {
  const int side = config_.image_resolution;
  const size_t expected = size_t{3} * side * side;
  if (image.resolution != side || image.chw.size() != expected) {
    throw std::invalid_argument("CLIP image of resolution " + std::to_string(image.resolution) +
                                " with " + std::to_string(image.chw.size()) +
                                " values; the model needs resolution " + std::to_string(side) +
                                " (" + std::to_string(expected) + " values)");
  }
}

Eigen::VectorXf ClipModel::encode_image(const ClipImage& image) const {
  check_image(image);
  return vit_ ? vit_->encode(image, *pool_) : resnet_->encode(image, *pool_);
}

std::vector<Eigen::VectorXf> ClipModel::encode_images(const std::vector<ClipImage>& images) const {
  for (const ClipImage& image : images) check_image(image);
  if (vit_) return vit_->encode(images, *pool_);
  std::vector<Eigen::VectorXf> embeddings;
  for (const ClipImage& image : images) embeddings.push_back(resnet_->encode(image, *pool_));
  return embeddings;
}

Eigen::VectorXf ClipModel::encode_text(const std::vector<int>& tokens) const {
  return text_.encode(tokens, *pool_);
}

RowMatrix ClipModel::dense_features(const ClipImage& image) const {
  check_image(image);
  return vit_ ? vit_->dense_features(image, *pool_) : resnet_->dense_features(image, *pool_);
}

int ClipModel::dense_grid() const { return vit_ ? vit_->grid() : resnet_->grid(); }

}  // namespace vlpg
