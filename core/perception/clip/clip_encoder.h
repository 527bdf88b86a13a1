#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_ENCODER_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_ENCODER_H_

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/perception/clip/clip_model.h"
#include "core/perception/clip/clip_tokenizer.h"
#include "core/perception/clip/text_embedding_cache.h"
#include "core/perception/encoder.h"

namespace vlpg {

struct ClipEncoderOptions {
  std::filesystem::path weights;  // .safetensors with openai/CLIP state-dict names; required.
  std::filesystem::path vocab;    // bpe_simple_vocab_16e6.txt.gz; required.
  ClipModelOptions model;         // Threads and text heads (defaults: 1 thread, width / 64).
  // Distinct prompts whose embeddings are kept (least recently used evicted); 0 keeps none.
  int text_cache_entries = 256;
};

// The real vision-language encoder: CLIP's preprocessing, tokenizer and forward pass, returning
// unit vectors. Immutable after construction; safe to call concurrently.
class ClipEncoder : public Encoder {
 public:
  // Loads weights and vocabulary from 'options'. Throws SafetensorsError, ClipConfigError,
  // ClipTokenizerError or std::invalid_argument.
  explicit ClipEncoder(const ClipEncoderOptions& options);
  // Wraps a built 'model' and 'tokenizer'; 'weights_hash' stands for the weights in id().
  ClipEncoder(ClipModel model, ClipTokenizer tokenizer, uint64_t weights_hash,
              int text_cache_entries = ClipEncoderOptions{}.text_cache_entries);

  int dim() const override { return model_.config().embed_dim; }
  // "clip:<arch>:xxh3-<16 hex digits of the weights file's XXH3-64 hash>". Ids before the
  // "xxh3-" tag held the file's FNV-1a hash (docs/clip_performance.md tells how to migrate).
  std::string id() const override { return id_; }
  std::vector<float> encode_text(std::string_view text) const override;
  std::vector<float> encode_image(const cv::Mat& image) const override;
  // encode_image of each of 'images' in one pass over the weights (a ViT's GEMMs run all
  // frames' tokens at once).
  std::vector<std::vector<float>> encode_images(const std::vector<cv::Mat>& images) const;

  const ClipModel& model() const { return model_; }
  const ClipTokenizer& tokenizer() const { return tokenizer_; }
  const TextEmbeddingCache& text_cache() const { return *text_cache_; }

 private:
  ClipModel model_;
  ClipTokenizer tokenizer_;
  std::string id_;
  std::unique_ptr<TextEmbeddingCache> text_cache_;  // Mutable behind its lock.
};

// The XXH3-64 hash (seed 0) of the bytes of the file at 'path': an identity check that tells
// weight files apart, not a security measure. Throws std::runtime_error if the file cannot be
// read.
uint64_t xxh3_file_hash(const std::filesystem::path& path);

// The 64-bit FNV-1a hash of the file at 'path', which encoder ids held before "xxh3-": kept to
// name a database's old id when migrating it (it reads a byte per step, ~1 s per 500 MB).
// Throws std::runtime_error if the file cannot be read.
uint64_t fnv1a_file_hash(const std::filesystem::path& path);

// The encoder id of CLIP weights of architecture 'arch' whose file hashes to 'xxh3'.
std::string clip_encoder_id(const std::string& arch, uint64_t xxh3);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_ENCODER_H_
