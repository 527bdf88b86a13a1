#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_TRANSFORMER_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_TRANSFORMER_H_

#include <string>
#include <vector>

#include "core/perception/clip/clip_ops.h"
#include "core/perception/clip/safetensors.h"

namespace vlpg {

// One pre-norm residual block of CLIP: x += attn(ln_1(x)); x += mlp(ln_2(x)), with a
// QuickGELU MLP of 4 x width.
struct ResidualAttentionBlock {
  LayerNorm ln_1;
  Linear in_proj;   // 3 width x width: query, key and value projections stacked.
  Linear out_proj;  // width x width.
  LayerNorm ln_2;
  Linear c_fc;    // 4 width x width.
  Linear c_proj;  // width x 4 width.
};

// The stack of residual attention blocks shared by the ViT image tower and the text tower.
class ClipTransformer {
 public:
  // Loads blocks "<prefix>resblocks.N." for N in [0, 'layers') of 'width' channels, packed
  // for the kernels of 'simd'.
  ClipTransformer(const TensorMap& weights, const std::string& prefix, int width, int layers,
                  int heads, SimdLevel simd);

  // Runs blocks [0, 'end_layer') over 'x' (tokens x width); 'causal' masks later tokens.
  // 'sequence_length' > 0 makes 'x' a stack of sequences of that many tokens that attend within
  // their own sequence only (frames embedded in one pass); 0: one sequence.
  RowMatrix forward(RowMatrix x, bool causal, ClipThreadPool& pool, int end_layer,
                    int sequence_length = 0) const;
  RowMatrix forward(RowMatrix x, bool causal, ClipThreadPool& pool) const {
    return forward(std::move(x), causal, pool, layers());
  }

  // The value path of block 'layer' (out_proj(v(ln_1(x)))) without residual or MLP, MaskCLIP's
  // dense features: each token's output depends on that token only.
  RowMatrix value_path(const RowMatrix& x, int layer, ClipThreadPool& pool) const;

  int layers() const { return static_cast<int>(blocks_.size()); }
  int width() const { return width_; }

 private:
  RowMatrix attention(const ResidualAttentionBlock& block, const RowMatrix& x, bool causal,
                      ClipThreadPool& pool, int sequence_length) const;

  int width_;
  int heads_;
  std::vector<ResidualAttentionBlock> blocks_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_TRANSFORMER_H_
