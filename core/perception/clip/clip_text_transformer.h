#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_TEXT_TRANSFORMER_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_TEXT_TRANSFORMER_H_

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/perception/clip/clip_config.h"
#include "core/perception/clip/clip_ops.h"
#include "core/perception/clip/clip_transformer.h"

namespace vlpg {

// CLIP's text tower: token and position embeddings, a causal transformer, ln_final at the end
// token (the highest id, as the reference's argmax), and the text projection.
class ClipTextTransformer {
 public:
  ClipTextTransformer(const TensorMap& weights, const ClipConfig& config, SimdLevel simd);

  // The unnormalised embedding of 'tokens' (context_length ids: start, BPE ids, end, zeros).
  // Only positions up to the end token are computed: the causal mask makes later ones irrelevant
  // to it. Throws std::invalid_argument on a wrong length or an id outside the vocabulary.
  Eigen::VectorXf encode(const std::vector<int>& tokens, ClipThreadPool& pool) const;

 private:
  int context_length_;
  // vocab x width, where the weights were loaded (a mapped file keeps only the rows read
  // resident: of 49408 rows, the few of the prompts).
  std::shared_ptr<const float> token_embedding_;
  int vocab_size_;
  int width_;
  RowMatrix positional_embedding_;  // context x width.
  ClipTransformer transformer_;
  LayerNorm ln_final_;
  Linear text_projection_;  // embed_dim x width: text_projection transposed, no bias.
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_TEXT_TRANSFORMER_H_
