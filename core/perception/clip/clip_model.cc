#include "core/perception/clip/clip_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vlpg {
namespace {

const ClipModelOptions& validated(const ClipModelOptions& options) {
  if (options.num_threads < 1) {
    throw std::invalid_argument("ClipModelOptions::num_threads is " +
                                std::to_string(options.num_threads) + ", must be >= 1");
  }
  if (options.text_heads < 0) {
    throw std::invalid_argument("ClipModelOptions::text_heads is " +
                                std::to_string(options.text_heads) + ", must be >= 0");
  }
  return options;
}

}  // namespace

ClipModel::ClipModel(const TensorMap& weights, const ClipModelOptions& options)
    : options_(validated(options)),
      config_(infer_clip_config(weights, options.text_heads)),
      text_(weights, config_),
      logit_scale_(std::exp(weights.at("logit_scale", {}).values[0])) {
  if (config_.vision_is_vit) {
    vit_.emplace(weights, config_);
  } else {
    resnet_.emplace(weights, config_);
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
  return vit_ ? vit_->encode(image, options_.num_threads)
              : resnet_->encode(image, options_.num_threads);
}

Eigen::VectorXf ClipModel::encode_text(const std::vector<int>& tokens) const {
  return text_.encode(tokens, options_.num_threads);
}

RowMatrix ClipModel::dense_features(const ClipImage& image) const {
  check_image(image);
  return vit_ ? vit_->dense_features(image, options_.num_threads)
              : resnet_->dense_features(image, options_.num_threads);
}

int ClipModel::dense_grid() const { return vit_ ? vit_->grid() : resnet_->grid(); }

}  // namespace vlpg
