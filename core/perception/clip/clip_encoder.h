#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_ENCODER_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_ENCODER_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/perception/clip/clip_model.h"
#include "core/perception/clip/clip_tokenizer.h"
#include "core/perception/encoder.h"

namespace vlpg {

struct ClipEncoderOptions {
  std::filesystem::path weights;  // .safetensors with openai/CLIP state-dict names; required.
  std::filesystem::path vocab;    // bpe_simple_vocab_16e6.txt.gz; required.
  ClipModelOptions model;         // Threads and text heads (defaults: 1 thread, width / 64).
};

// The real vision-language encoder: CLIP's preprocessing, tokenizer and forward pass, returning
// unit vectors. Immutable after construction; safe to call concurrently.
class ClipEncoder : public Encoder {
 public:
  // Loads weights and vocabulary from 'options'. Throws SafetensorsError, ClipConfigError,
  // ClipTokenizerError or std::invalid_argument.
  explicit ClipEncoder(const ClipEncoderOptions& options);
  // Wraps a built 'model' and 'tokenizer'; 'weights_hash' stands for the weights in id().
  ClipEncoder(ClipModel model, ClipTokenizer tokenizer, uint64_t weights_hash);

  int dim() const override { return model_.config().embed_dim; }
  // "clip:<arch>:<16 hex digits of the weights file's FNV-1a hash>".
  std::string id() const override { return id_; }
  std::vector<float> encode_text(std::string_view text) const override;
  std::vector<float> encode_image(const cv::Mat& image) const override;

  const ClipModel& model() const { return model_; }
  const ClipTokenizer& tokenizer() const { return tokenizer_; }

 private:
  ClipModel model_;
  ClipTokenizer tokenizer_;
  std::string id_;
};

// The 64-bit FNV-1a hash of the bytes of the file at 'path': an identity check that tells weight
// files apart, not a security measure. Throws std::runtime_error if the file cannot be read.
uint64_t fnv1a_file_hash(const std::filesystem::path& path);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_ENCODER_H_
