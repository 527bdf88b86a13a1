#include "core/perception/clip/clip_config.h"

#include <cmath>
#include <set>

namespace vlpg {
namespace {

// Counts the distinct block indices N of names "<prefix>N.<anything>".
int count_blocks(const TensorMap& weights, const std::string& prefix) {
  std::set<int> indices;
  for (const auto& [name, tensor] : weights.tensors()) {
    if (name.rfind(prefix, 0) != 0) continue;
    const size_t dot = name.find('.', prefix.size());
    if (dot == std::string::npos || dot == prefix.size()) continue;
    indices.insert(std::stoi(name.substr(prefix.size(), dot - prefix.size())));
  }
  return static_cast<int>(indices.size());
}

int dim(const TensorMap& weights, const std::string& name, size_t axis) {
  const TensorView& tensor = weights.at(name);
  if (tensor.shape.size() <= axis) {
    throw ClipConfigError(weights.source() + ": tensor '" + name + "' has " +
                          std::to_string(tensor.shape.size()) + " axes, needs more than " +
                          std::to_string(axis));
  }
  return static_cast<int>(tensor.shape[axis]);
}

// The side of a square grid of 'cells' cells; throws when 'cells' is not a square.
int square_side(const TensorMap& weights, const std::string& name, int cells) {
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(cells))));
  if (side * side != cells || side == 0) {
    throw ClipConfigError(weights.source() + ": tensor '" + name + "' gives " +
                          std::to_string(cells) + " positions, not a square grid");
  }
  return side;
}

void check_heads(const std::string& tower, int width, int heads) {
  if (heads <= 0 || width % heads != 0) {
    throw ClipConfigError(tower + " width " + std::to_string(width) + " does not split into " +
                          std::to_string(heads) + " heads");
  }
}

}  // namespace

ClipConfig infer_clip_config(const TensorMap& weights, int text_heads) {
  ClipConfig config;
  config.vision_is_vit = weights.contains("visual.proj");
  if (config.vision_is_vit) {
    config.vision_width = dim(weights, "visual.conv1.weight", 0);
    config.vision_patch_size = dim(weights, "visual.conv1.weight", 3);
    config.vision_layers = count_blocks(weights, "visual.transformer.resblocks.");
    const int grid = square_side(weights, "visual.positional_embedding",
                                 dim(weights, "visual.positional_embedding", 0) - 1);
    config.image_resolution = grid * config.vision_patch_size;
    config.vision_heads = config.vision_width / 64;
    check_heads("vision", config.vision_width, config.vision_heads);
  } else {
    for (int stage = 0; stage < 4; ++stage) {
      config.resnet_layers[stage] =
          count_blocks(weights, "visual.layer" + std::to_string(stage + 1) + ".");
      if (config.resnet_layers[stage] == 0) {
        throw ClipConfigError(weights.source() +
                              ": no visual.proj (so not a ViT) and no blocks in "
                              "visual.layer" +
                              std::to_string(stage + 1) + " (so not a ResNet)");
      }
    }
    config.vision_width = dim(weights, "visual.layer1.0.conv1.weight", 0);
    const int output_side =
        square_side(weights, "visual.attnpool.positional_embedding",
                    dim(weights, "visual.attnpool.positional_embedding", 0) - 1);
    config.image_resolution = output_side * 32;
    config.vision_heads = config.vision_width * 32 / 64;
    check_heads("attention pool", config.vision_width * 32, config.vision_heads);
  }
  config.embed_dim = dim(weights, "text_projection", 1);
  config.context_length = dim(weights, "positional_embedding", 0);
  config.vocab_size = dim(weights, "token_embedding.weight", 0);
  config.transformer_width = dim(weights, "ln_final.weight", 0);
  config.transformer_layers = count_blocks(weights, "transformer.resblocks.");
  config.transformer_heads = text_heads > 0 ? text_heads : config.transformer_width / 64;
  check_heads("text", config.transformer_width, config.transformer_heads);
  return config;
}

}  // namespace vlpg
