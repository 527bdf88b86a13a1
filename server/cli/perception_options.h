#ifndef VLPG_SERVER_CLI_PERCEPTION_OPTIONS_H_
#define VLPG_SERVER_CLI_PERCEPTION_OPTIONS_H_

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/perception/detector.h"
#include "core/perception/encoder.h"
#include "core/sim/world_object.h"

namespace vlpg::server {

// What `--perception sim|clip` and its companions select, for explore, eval and serve alike.
struct PerceptionOptions {
  // "sim": the simulated encoder and detector (they read the simulator's visible objects);
  // "clip": CLIP on the rendered frames (image tower for graph nodes, text tower for queries,
  // MaskCLIP boxes for missions).
  std::string kind = "sim";
  std::filesystem::path clip_weights;  // .safetensors; empty: the shipped sim_clip model.
  std::filesystem::path clip_vocab;    // BPE merges list; empty: the one shipped beside it.
  int clip_threads = 1;                // Threads of one CLIP forward pass, >= 1.
  // A frame holds the phrase only when some cell's cosine similarity to its prompt reaches this
  // (ClipDetectorOptions::min_peak_similarity); the shipped model was trained to put present
  // objects above 0.3 and absent ones below (docs/sim_clip_model.md). In [-1, 1].
  double clip_min_peak_similarity = 0.3;

  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// The encoder and the detector one run uses. 'detector' is null for kind "sim": the simulated
// robot then detects in its camera views with its own SimDetector.
struct Perception {
  std::shared_ptr<const Encoder> encoder;
  std::shared_ptr<const Detector> detector;
  std::string description;  // For the store's encoder table.
};

// Builds what 'options' selects for a world of 'objects' (the simulated encoder's vocabulary). A
// model or merges file that cannot be used throws UsageError naming the file and the reason (an
// exit-2 start-up error).
Perception make_perception(const PerceptionOptions& options,
                           const std::vector<WorldObject>& objects);

// Where the shipped sim_clip model lives: <exe>/../share/vlpg-nav/models/sim_clip when
// installed, else the source tree's server/models/sim_clip; never the working directory.
std::filesystem::path shipped_model_dir();

// 'weights' / 'vocab', or when empty the shipped model's file of that kind.
std::filesystem::path clip_weights_or_shipped(const std::filesystem::path& weights);
std::filesystem::path clip_vocab_or_shipped(const std::filesystem::path& vocab);

// Applies '--perception', '--clip-weights', '--clip-vocab', '--clip-threads' or
// '--clip-min-peak' with 'value' to 'options'. Returns false for any other flag; throws
// UsageError for a bad value.
bool parse_perception_flag(const std::string& flag, const std::string& value,
                           PerceptionOptions& options);

// The help lines of those flags.
std::string perception_usage();

}  // namespace vlpg::server

#endif  // VLPG_SERVER_CLI_PERCEPTION_OPTIONS_H_
