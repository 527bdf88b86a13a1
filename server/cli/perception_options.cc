#include "server/cli/perception_options.h"

#include <system_error>

#include "core/options/option_checks.h"
#include "core/perception/clip/clip_config.h"
#include "core/perception/clip/clip_encoder.h"
#include "core/perception/clip/safetensors.h"
#include "core/perception/clip_frame_detector.h"
#include "core/sim/sim_encoder.h"
#include "server/cli/cli_options.h"

#ifndef VLPG_SOURCE_DIR
#error "VLPG_SOURCE_DIR must name the source tree (server/CMakeLists.txt defines it)"
#endif

namespace vlpg::server {
namespace {

constexpr char kWeightsFile[] = "sim_clip.safetensors";
constexpr char kVocabFile[] = "bpe_simple_vocab_16e6.txt.gz";
constexpr int kClipVocabularySize = ClipTokenizer::kEndOfText + 1;  // CLIP's BPE ids.
constexpr int kMinContextLength = 16;  // Room for "a photo of a {phrase}." and its end token.

// The model's tokenizer-facing shapes match CLIP's BPE merges list, or UsageError names them.
void check_tokenizer_fit(const ClipEncoder& encoder, const std::filesystem::path& weights) {
  const ClipConfig& c = encoder.model().config();
  if (c.vocab_size != kClipVocabularySize) {
    throw UsageError("--clip-weights " + weights.string() + ": token_embedding has " +
                     std::to_string(c.vocab_size) + " rows, CLIP's tokenizer makes " +
                     std::to_string(kClipVocabularySize) + " ids");
  }
  if (c.context_length < kMinContextLength) {
    throw UsageError("--clip-weights " + weights.string() + ": context length " +
                     std::to_string(c.context_length) + " is below " +
                     std::to_string(kMinContextLength));
  }
}

std::shared_ptr<const ClipEncoder> load_clip(const PerceptionOptions& o) {
  ClipEncoderOptions clip;
  clip.weights = clip_weights_or_shipped(o.clip_weights);
  clip.vocab = clip_vocab_or_shipped(o.clip_vocab);
  clip.model.num_threads = o.clip_threads;
  std::shared_ptr<const ClipEncoder> encoder;
  try {
    const ClipTokenizer tokenizer = ClipTokenizer::load(clip.vocab);
    try {
      encoder = std::make_shared<const ClipEncoder>(ClipModel::load(clip.weights, clip.model),
                                                    tokenizer, xxh3_file_hash(clip.weights));
    } catch (const std::exception& e) {
      throw UsageError("--clip-weights " + clip.weights.string() + ": " + e.what());
    }
  } catch (const ClipTokenizerError& e) {
    throw UsageError("--clip-vocab " + clip.vocab.string() + ": not CLIP's BPE merges list (" +
                     e.what() + ")");
  }
  check_tokenizer_fit(*encoder, clip.weights);
  return encoder;
}

}  // namespace

void PerceptionOptions::validate() const {
  const OptionChecks checks("PerceptionOptions");
  if (kind != "sim" && kind != "clip") checks.fail("kind", "'" + kind + "' is not sim or clip");
  checks.require(clip_threads >= 1, "clip_threads", clip_threads, ">= 1");
  checks.require(clip_min_peak_similarity >= -1.0 && clip_min_peak_similarity <= 1.0,
                 "clip_min_peak_similarity", clip_min_peak_similarity, "in [-1, 1]");
}

std::filesystem::path shipped_model_dir() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / "share" / "vlpg-nav" / "models" / "sim_clip";
    if (std::filesystem::exists(installed / kWeightsFile, error)) return installed;
  }
  return std::filesystem::path(VLPG_SOURCE_DIR) / "server" / "models" / "sim_clip";
}

std::filesystem::path clip_weights_or_shipped(const std::filesystem::path& weights) {
  return weights.empty() ? shipped_model_dir() / kWeightsFile : weights;
}

std::filesystem::path clip_vocab_or_shipped(const std::filesystem::path& vocab) {
  return vocab.empty() ? shipped_model_dir() / kVocabFile : vocab;
}

Perception make_perception(const PerceptionOptions& o, const std::vector<WorldObject>& objects) {
  o.validate();
  if (o.kind == "sim") {
    return {std::make_shared<const SimEncoder>(objects, SimEncoderOptions{}), nullptr,
            "simulated concept encoder (stand-in for CLIP, docs/architecture.md)"};
  }
  std::shared_ptr<const ClipEncoder> encoder = load_clip(o);
  ClipDetectorOptions detector;
  detector.min_peak_similarity = o.clip_min_peak_similarity;
  return {encoder, std::make_shared<const ClipFrameDetector>(encoder, detector),
          "CLIP (openai/CLIP weights, C++ forward pass on Eigen)"};
}

bool parse_perception_flag(const std::string& flag, const std::string& value,
                           PerceptionOptions& o) {
  if (flag == "--perception") {
    if (value != "sim" && value != "clip") {
      throw UsageError("--perception: expected sim or clip, got '" + value + "'");
    }
    o.kind = value;
  } else if (flag == "--clip-weights") {
    o.clip_weights = value;
  } else if (flag == "--clip-vocab") {
    o.clip_vocab = value;
  } else if (flag == "--clip-threads") {
    o.clip_threads = parse_int(flag, value, 1);
  } else if (flag == "--clip-min-peak") {
    o.clip_min_peak_similarity = parse_double(flag, value, -1.0 - 1e-12);
    if (o.clip_min_peak_similarity > 1.0) throw UsageError("--clip-min-peak: must be <= 1");
  } else {
    return false;
  }
  return true;
}

std::string perception_usage() {
  return R"(  --perception sim|clip  sim: the simulated encoder and detector; clip: CLIP on the
                         rendered frames (default sim)
  --clip-weights FILE    CLIP .safetensors (default: the shipped sim_clip model)
  --clip-vocab FILE      CLIP's BPE merges list (default: the one shipped with it)
  --clip-threads N       threads of one CLIP forward pass (default 1)
  --clip-min-peak S      detector presence threshold, cosine similarity (default 0.3)
)";
}

}  // namespace vlpg::server
