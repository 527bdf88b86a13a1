#ifndef VLPG_TESTS_CORE_PERCEPTION_CLIP_CLIP_TEST_WEIGHTS_H_
#define VLPG_TESTS_CORE_PERCEPTION_CLIP_CLIP_TEST_WEIGHTS_H_

// Builds CLIP state dicts in memory (random or constant weights of any width), so tests and
// benchmarks need no weight file.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/perception/clip/safetensors.h"

namespace vlpg::testing {

// The text tower's shape.
struct TextShape {
  int width = 512;
  int layers = 12;
  int context = 77;
  int vocab = 49408;
};

// ViT-B/32's image tower by default.
struct VitShape {
  int width = 768;
  int layers = 12;
  int patch = 32;
  int grid = 7;
};

// RN50's image tower by default.
struct ResNetShape {
  int width = 64;
  std::array<int, 4> layers = {3, 4, 6, 3};
  int grid = 7;
};

// Fills tensors with uniform values in [-scale, scale] (xorshift, seeded), norms with weight 1.
class WeightBuilder {
 public:
  explicit WeightBuilder(uint64_t seed) : state_(seed * 2654435761u + 1) {}

  void add(TensorMap& map, const std::string& name, std::vector<int64_t> shape, float scale) {
    int64_t count = 1;
    for (const int64_t d : shape) count *= d;
    Tensor tensor{std::move(shape), std::vector<float>(static_cast<size_t>(count))};
    for (float& v : tensor.values) v = scale * next();
    map.insert(name, std::move(tensor));
  }
  void constant(TensorMap& map, const std::string& name, std::vector<int64_t> shape, float value) {
    int64_t count = 1;
    for (const int64_t d : shape) count *= d;
    map.insert(name,
               Tensor{std::move(shape), std::vector<float>(static_cast<size_t>(count), value)});
  }
  void layer_norm(TensorMap& map, const std::string& prefix, int width) {
    constant(map, prefix + ".weight", {width}, 1.0f);
    add(map, prefix + ".bias", {width}, 0.1f);
  }
  void batch_norm(TensorMap& map, const std::string& prefix, int width) {
    constant(map, prefix + ".weight", {width}, 1.0f);
    add(map, prefix + ".bias", {width}, 0.1f);
    add(map, prefix + ".running_mean", {width}, 0.1f);
    constant(map, prefix + ".running_var", {width}, 1.0f);
  }
  void conv(TensorMap& map, const std::string& name, int out, int in, int kernel) {
    add(map, name, {out, in, kernel, kernel}, 1.0f / static_cast<float>(kernel * kernel * in));
  }
  void transformer(TensorMap& map, const std::string& prefix, int width, int layers) {
    const float s = 1.0f / static_cast<float>(width);
    for (int i = 0; i < layers; ++i) {
      const std::string p = prefix + "resblocks." + std::to_string(i) + ".";
      layer_norm(map, p + "ln_1", width);
      layer_norm(map, p + "ln_2", width);
      add(map, p + "attn.in_proj_weight", {3 * width, width}, s);
      add(map, p + "attn.in_proj_bias", {3 * width}, 0.01f);
      add(map, p + "attn.out_proj.weight", {width, width}, s);
      add(map, p + "attn.out_proj.bias", {width}, 0.01f);
      add(map, p + "mlp.c_fc.weight", {4 * width, width}, s);
      add(map, p + "mlp.c_fc.bias", {4 * width}, 0.01f);
      add(map, p + "mlp.c_proj.weight", {width, 4 * width}, s / 2);
      add(map, p + "mlp.c_proj.bias", {width}, 0.01f);
    }
  }

 private:
  float next() {  // Uniform in [-1, 1).
    state_ ^= state_ << 13;
    state_ ^= state_ >> 7;
    state_ ^= state_ << 17;
    return static_cast<float>(state_ >> 40) / static_cast<float>(1 << 23) - 1.0f;
  }
  uint64_t state_;
};

inline void add_text_tower(WeightBuilder& b, TensorMap& map, const TextShape& text, int embed) {
  b.add(map, "token_embedding.weight", {text.vocab, text.width}, 0.02f);
  b.add(map, "positional_embedding", {text.context, text.width}, 0.01f);
  b.transformer(map, "transformer.", text.width, text.layers);
  b.layer_norm(map, "ln_final", text.width);
  b.add(map, "text_projection", {text.width, embed}, 1.0f / static_cast<float>(text.width));
  b.constant(map, "logit_scale", {}, 4.6052f);
}

// A ViT CLIP with random weights: ViT-B/32 by default (embed 512).
inline TensorMap random_vit_weights(const VitShape& vit = {}, const TextShape& text = {},
                                    int embed = 512, uint64_t seed = 1) {
  TensorMap map("random ViT weights");
  WeightBuilder b(seed);
  b.conv(map, "visual.conv1.weight", vit.width, 3, vit.patch);
  b.add(map, "visual.class_embedding", {vit.width}, 0.1f);
  b.add(map, "visual.positional_embedding", {vit.grid * vit.grid + 1, vit.width}, 0.1f);
  b.layer_norm(map, "visual.ln_pre", vit.width);
  b.transformer(map, "visual.transformer.", vit.width, vit.layers);
  b.layer_norm(map, "visual.ln_post", vit.width);
  b.add(map, "visual.proj", {vit.width, embed}, 1.0f / static_cast<float>(vit.width));
  add_text_tower(b, map, text, embed);
  return map;
}

// A modified-ResNet CLIP with random weights: RN50 by default (embed 1024).
inline TensorMap random_resnet_weights(const ResNetShape& resnet = {}, const TextShape& text = {},
                                       int embed = 1024, uint64_t seed = 1) {
  TensorMap map("random ResNet weights");
  WeightBuilder b(seed);
  const int w = resnet.width;
  b.conv(map, "visual.conv1.weight", w / 2, 3, 3);
  b.conv(map, "visual.conv2.weight", w / 2, w / 2, 3);
  b.conv(map, "visual.conv3.weight", w, w / 2, 3);
  for (int i = 1; i <= 3; ++i)
    b.batch_norm(map, "visual.bn" + std::to_string(i), i < 3 ? w / 2 : w);
  int inplanes = w;
  for (int stage = 0; stage < 4; ++stage) {
    const int planes = w << stage;
    for (int i = 0; i < resnet.layers[stage]; ++i) {
      const std::string p = "visual.layer" + std::to_string(stage + 1) + "." + std::to_string(i);
      b.conv(map, p + ".conv1.weight", planes, inplanes, 1);
      b.conv(map, p + ".conv2.weight", planes, planes, 3);
      b.conv(map, p + ".conv3.weight", planes * 4, planes, 1);
      for (int j = 1; j <= 3; ++j)
        b.batch_norm(map, p + ".bn" + std::to_string(j), j < 3 ? planes : planes * 4);
      if (i == 0) {
        b.conv(map, p + ".downsample.0.weight", planes * 4, inplanes, 1);
        b.batch_norm(map, p + ".downsample.1", planes * 4);
      }
      inplanes = planes * 4;
    }
  }
  const int pool = w * 32;
  b.add(map, "visual.attnpool.positional_embedding", {resnet.grid * resnet.grid + 1, pool}, 0.1f);
  for (const char* proj : {"q_proj", "k_proj", "v_proj"}) {
    b.add(map, std::string("visual.attnpool.") + proj + ".weight", {pool, pool},
          1.0f / static_cast<float>(pool));
    b.add(map, std::string("visual.attnpool.") + proj + ".bias", {pool}, 0.01f);
  }
  b.add(map, "visual.attnpool.c_proj.weight", {embed, pool}, 1.0f / static_cast<float>(pool));
  b.add(map, "visual.attnpool.c_proj.bias", {embed}, 0.01f);
  add_text_tower(b, map, text, embed);
  return map;
}

}  // namespace vlpg::testing

#endif  // VLPG_TESTS_CORE_PERCEPTION_CLIP_CLIP_TEST_WEIGHTS_H_
