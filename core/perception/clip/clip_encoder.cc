#include "core/perception/clip/clip_encoder.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <utility>

// Header-only: the hash is compiled in, so the binary needs no libxxhash at run time.
#define XXH_INLINE_ALL
#include <xxhash.h>

#include "core/options/option_checks.h"
#include "core/perception/clip/clip_preprocess.h"

namespace vlpg {
namespace {

constexpr uint64_t kFnvOffsetBasis = 14695981039346656037ull;  // FNV-1a 64-bit parameters.
constexpr uint64_t kFnvPrime = 1099511628211ull;
constexpr size_t kHashChunkBytes = size_t{1} << 20;

std::vector<float> unit(const Eigen::VectorXf& v) {
  const Eigen::VectorXf n = v.normalized();
  return std::vector<float>(n.data(), n.data() + n.size());
}

// Reads the file at 'path' in chunks, handing each to 'consume'.
template <typename Consume>
void read_chunks(const std::filesystem::path& path, Consume consume) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path.string() + ": cannot open for hashing");
  std::vector<char> buffer(kHashChunkBytes);
  while (file) {
    file.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    consume(buffer.data(), static_cast<size_t>(file.gcount()));
  }
  if (file.bad()) throw std::runtime_error(path.string() + ": read failed while hashing");
}

size_t validated_entries(int text_cache_entries) {
  const OptionChecks checks("ClipEncoderOptions");
  checks.require(text_cache_entries >= 0, "text_cache_entries", text_cache_entries, ">= 0");
  return static_cast<size_t>(text_cache_entries);
}

}  // namespace

std::string clip_encoder_id(const std::string& arch, uint64_t xxh3) {
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(xxh3));
  return "clip:" + arch + ":xxh3-" + hex;
}

uint64_t xxh3_file_hash(const std::filesystem::path& path) {
  const std::unique_ptr<XXH3_state_t, decltype(&XXH3_freeState)> state(XXH3_createState(),
                                                                       &XXH3_freeState);
  if (!state || XXH3_64bits_reset(state.get()) != XXH_OK) throw std::bad_alloc();
  read_chunks(path,
              [&](const char* data, size_t size) { XXH3_64bits_update(state.get(), data, size); });
  return XXH3_64bits_digest(state.get());
}

uint64_t fnv1a_file_hash(const std::filesystem::path& path) {
  uint64_t hash = kFnvOffsetBasis;
  read_chunks(path, [&](const char* data, size_t size) {
    for (size_t i = 0; i < size; ++i)
      hash = (hash ^ static_cast<unsigned char>(data[i])) * kFnvPrime;
  });
  return hash;
}

ClipEncoder::ClipEncoder(const ClipEncoderOptions& options)
    : model_(ClipModel::load(options.weights, options.model)),
      tokenizer_(ClipTokenizer::load(options.vocab)),
      id_(clip_encoder_id(model_.config().arch(), xxh3_file_hash(options.weights))),
      text_cache_(
          std::make_unique<TextEmbeddingCache>(validated_entries(options.text_cache_entries))) {}

ClipEncoder::ClipEncoder(ClipModel model, ClipTokenizer tokenizer, uint64_t weights_hash,
                         int text_cache_entries)
    : model_(std::move(model)),
      tokenizer_(std::move(tokenizer)),
      id_(clip_encoder_id(model_.config().arch(), weights_hash)),
      text_cache_(std::make_unique<TextEmbeddingCache>(validated_entries(text_cache_entries))) {}

std::vector<float> ClipEncoder::encode_text(std::string_view text) const {
  if (std::optional<std::vector<float>> cached = text_cache_->find(text)) return *std::move(cached);
  std::vector<float> embedding =
      unit(model_.encode_text(tokenizer_.tokenize(text, model_.config().context_length)));
  text_cache_->insert(text, embedding);
  return embedding;
}

std::vector<float> ClipEncoder::encode_image(const cv::Mat& image) const {
  return unit(model_.encode_image(clip_preprocess(image, model_.config().image_resolution)));
}

std::vector<std::vector<float>> ClipEncoder::encode_images(
    const std::vector<cv::Mat>& images) const {
  std::vector<ClipImage> inputs;
  inputs.reserve(images.size());
  for (const cv::Mat& image : images) {
    inputs.push_back(clip_preprocess(image, model_.config().image_resolution));
  }
  std::vector<std::vector<float>> embeddings;
  for (const Eigen::VectorXf& e : model_.encode_images(inputs)) embeddings.push_back(unit(e));
  return embeddings;
}

}  // namespace vlpg
