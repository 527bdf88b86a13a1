#include "core/perception/clip/clip_text_transformer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vlpg {

ClipTextTransformer::ClipTextTransformer(const TensorMap& weights, const ClipConfig& config,
                                         SimdLevel simd)
    : context_length_(config.context_length),
      token_embedding_(share_matrix(weights, "token_embedding.weight", config.vocab_size,
                                    config.transformer_width)),
      vocab_size_(config.vocab_size),
      width_(config.transformer_width),
      positional_embedding_(load_matrix(weights, "positional_embedding", config.context_length,
                                        config.transformer_width)),
      transformer_(weights, "transformer.", config.transformer_width, config.transformer_layers,
                   config.transformer_heads, simd),
      ln_final_(load_layer_norm(weights, "ln_final", config.transformer_width)),
      text_projection_{load_packed(weights, "text_projection", config.transformer_width,
                                   config.embed_dim, simd, true),
                       {}} {}

Eigen::VectorXf ClipTextTransformer::encode(const std::vector<int>& tokens,
                                            ClipThreadPool& pool) const {
  if (static_cast<int>(tokens.size()) != context_length_) {
    throw std::invalid_argument("CLIP text of " + std::to_string(tokens.size()) +
                                " tokens; the model needs exactly " +
                                std::to_string(context_length_));
  }
  for (const int id : tokens) {
    if (id < 0 || id >= vocab_size_) {
      throw std::invalid_argument("CLIP token id " + std::to_string(id) +
                                  " outside the vocabulary of " + std::to_string(vocab_size_));
    }
  }
  const auto end = static_cast<int>(std::max_element(tokens.begin(), tokens.end()) -
                                    tokens.begin());  // First maximum, as torch.argmax.
  const Eigen::Map<const RowMatrix> token_embedding(token_embedding_.get(), vocab_size_, width_);
  RowMatrix x(end + 1, width_);
  for (int i = 0; i <= end; ++i) x.row(i) = token_embedding.row(tokens[i]);
  x += positional_embedding_.topRows(end + 1);
  x = transformer_.forward(std::move(x), true, pool);
  return apply(text_projection_, apply(ln_final_, x.bottomRows(1)), pool).transpose();
}

}  // namespace vlpg
