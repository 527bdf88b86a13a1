#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_CONFIG_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_CONFIG_H_

#include <array>
#include <stdexcept>
#include <string>

#include "core/perception/clip/safetensors.h"

namespace vlpg {

// Weights that do not form a CLIP model (missing towers, widths that do not split into heads);
// the message names the values.
class ClipConfigError : public std::invalid_argument {
 public:
  explicit ClipConfigError(const std::string& message) : std::invalid_argument(message) {}
};

// CLIP's architecture, as openai/CLIP's build_model infers it from the state-dict shapes.
struct ClipConfig {
  bool vision_is_vit = true;              // ViT image tower ("visual.proj" exists), else ResNet.
  int embed_dim = 0;                      // Joint embedding length.
  int image_resolution = 0;               // Input side, pixels.
  int vision_width = 0;                   // ViT width, or the ResNet stem width.
  int vision_layers = 0;                  // ViT blocks (ViT only).
  std::array<int, 4> resnet_layers = {};  // Bottlenecks per stage (ResNet only).
  int vision_patch_size = 0;              // Patch side, pixels (ViT only).
  int vision_heads = 0;        // ViT: width / 64; ResNet attention pool: width * 32 / 64.
  int context_length = 0;      // Text positions.
  int vocab_size = 0;          // Token embedding rows.
  int transformer_width = 0;   // Text width.
  int transformer_heads = 0;   // Text heads.
  int transformer_layers = 0;  // Text blocks.

  // "vit" or "resnet".
  std::string arch() const { return vision_is_vit ? "vit" : "resnet"; }
};

// Infers the configuration from the tensor shapes in 'weights'. 'text_heads' overrides the text
// head count; 0 takes transformer_width / 64 as build_model does. Throws ClipConfigError or
// SafetensorsError.
ClipConfig infer_clip_config(const TensorMap& weights, int text_heads);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_CONFIG_H_
