#include "core/perception/clip/clip_transformer.h"

#include <cassert>
#include <utility>

namespace vlpg {

ClipTransformer::ClipTransformer(const TensorMap& weights, const std::string& prefix, int width,
                                 int layers, int heads, SimdLevel simd)
    : width_(width), heads_(heads) {
  for (int i = 0; i < layers; ++i) {
    const std::string p = prefix + "resblocks." + std::to_string(i) + ".";
    blocks_.push_back(ResidualAttentionBlock{
        load_layer_norm(weights, p + "ln_1", width),
        Linear{load_packed(weights, p + "attn.in_proj_weight", 3 * width, width, simd),
               load_vector(weights, p + "attn.in_proj_bias", 3 * width)},
        load_linear(weights, p + "attn.out_proj", width, width, simd),
        load_layer_norm(weights, p + "ln_2", width),
        load_linear(weights, p + "mlp.c_fc", width, 4 * width, simd),
        load_linear(weights, p + "mlp.c_proj", 4 * width, width, simd)});
  }
}

RowMatrix ClipTransformer::attention(const ResidualAttentionBlock& block, const RowMatrix& x,
                                     bool causal, ClipThreadPool& pool, int sequence_length) const {
  const RowMatrix qkv = apply(block.in_proj, apply(block.ln_1, x), pool);
  const auto rows = static_cast<int>(x.rows());
  const int length = sequence_length > 0 ? sequence_length : rows;
  RowMatrix heads(rows, width_);
  for (int s = 0; s < rows; s += length) {
    const auto sequence = qkv.middleRows(s, length);
    heads.middleRows(s, length) = multi_head_attention(
        sequence.leftCols(width_), sequence.middleCols(width_, width_), sequence.rightCols(width_),
        heads_, causal, pool, block.in_proj.weight.level());
  }
  return apply(block.out_proj, heads, pool);
}

RowMatrix ClipTransformer::forward(RowMatrix x, bool causal, ClipThreadPool& pool, int end_layer,
                                   int sequence_length) const {
  assert(sequence_length == 0 || x.rows() % sequence_length == 0);
  for (int i = 0; i < end_layer; ++i) {
    const ResidualAttentionBlock& block = blocks_[i];
    x += attention(block, x, causal, pool, sequence_length);
    const RowMatrix hidden = apply(block.c_fc, apply(block.ln_2, x), pool, Activation::kQuickGelu);
    x += apply(block.c_proj, hidden, pool);
  }
  return x;
}

RowMatrix ClipTransformer::value_path(const RowMatrix& x, int layer, ClipThreadPool& pool) const {
  const ResidualAttentionBlock& block = blocks_[layer];
  RowMatrix qkv(x.rows(), 3 * width_);  // Only the value columns are computed.
  block.in_proj.weight.multiply(apply(block.ln_1, x), 2 * width_, 3 * width_, qkv);
  RowMatrix values = qkv.rightCols(width_);
  values.rowwise() += block.in_proj.bias.tail(width_);
  return apply(block.out_proj, values, pool);
}

}  // namespace vlpg
