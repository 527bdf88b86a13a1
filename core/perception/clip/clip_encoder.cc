#include "core/perception/clip/clip_encoder.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <utility>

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

std::string clip_id(const std::string& arch, uint64_t hash) {
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  return "clip:" + arch + ":" + hex;
}

}  // namespace

uint64_t fnv1a_file_hash(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path.string() + ": cannot open for hashing");
  std::vector<char> buffer(kHashChunkBytes);
  uint64_t hash = kFnvOffsetBasis;
  while (file) {
    file.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto count = static_cast<size_t>(file.gcount());
    for (size_t i = 0; i < count; ++i) {
      hash = (hash ^ static_cast<unsigned char>(buffer[i])) * kFnvPrime;
    }
  }
  if (file.bad()) throw std::runtime_error(path.string() + ": read failed while hashing");
  return hash;
}

ClipEncoder::ClipEncoder(const ClipEncoderOptions& options)
    : model_(ClipModel::load(options.weights, options.model)),
      tokenizer_(ClipTokenizer::load(options.vocab)),
      id_(clip_id(model_.config().arch(), fnv1a_file_hash(options.weights))) {}

ClipEncoder::ClipEncoder(ClipModel model, ClipTokenizer tokenizer, uint64_t weights_hash)
    : model_(std::move(model)),
      tokenizer_(std::move(tokenizer)),
      id_(clip_id(model_.config().arch(), weights_hash)) {}

std::vector<float> ClipEncoder::encode_text(std::string_view text) const {
  return unit(model_.encode_text(tokenizer_.tokenize(text, model_.config().context_length)));
}

std::vector<float> ClipEncoder::encode_image(const cv::Mat& image) const {
  return unit(model_.encode_image(clip_preprocess(image, model_.config().image_resolution)));
}

}  // namespace vlpg
