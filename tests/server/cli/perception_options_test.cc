#include "server/cli/perception_options.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/perception/clip/clip_encoder.h"
#include "core/sim/sim_encoder.h"
#include "server/cli/cli_options.h"
#include "server/world/world_json.h"

namespace vlpg::server {
namespace {

const std::string kSharedClip = std::string(VLPG_SHARED_DIR) + "/clip/";
const std::filesystem::path kShipped =
    std::filesystem::path(VLPG_SOURCE_DIR) / "server/models/sim_clip";

// The message of the UsageError make_perception() throws for 'options' ("" if none).
std::string usage_error(const PerceptionOptions& options) {
  try {
    make_perception(options, {});
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(PerceptionOptionsTest, SimIsTheSimulatedEncoderWithoutAFrameDetector) {
  const World world =
      load_world(std::filesystem::path(VLPG_SOURCE_DIR) / "server/worlds/two_bedroom_house");
  const Perception p = make_perception(PerceptionOptions{}, world.objects);
  EXPECT_NE(dynamic_cast<const SimEncoder*>(p.encoder.get()), nullptr);
  EXPECT_EQ(p.detector, nullptr);
}

TEST(PerceptionOptionsTest, ClipWithNoFilesLoadsTheShippedModelFromTheSourceTree) {
  EXPECT_EQ(shipped_model_dir(), kShipped);
  PerceptionOptions options;
  options.kind = "clip";
  const Perception p = make_perception(options, {});
  const auto* clip = dynamic_cast<const ClipEncoder*>(p.encoder.get());
  ASSERT_NE(clip, nullptr);
  EXPECT_EQ(clip->model().config().context_length, 77);
  EXPECT_NE(p.detector, nullptr);
  const std::vector<float> text = clip->encode_text("A photo of television");
  EXPECT_EQ(static_cast<int>(text.size()), clip->dim());
}

// `vlpg-nav explore --perception clip` named its graphs with the weights' old FNV-1a id while
// `serve --perception clip` (ClipEncoder's own) used XXH3, so serve refused an explored graph
// as another encoder's.
TEST(PerceptionOptionsTest, ClipIsNamedAsTheServiceNamesIt) {
  PerceptionOptions options;
  options.kind = "clip";
  const Perception p = make_perception(options, {});
  ClipEncoderOptions service;
  service.weights = clip_weights_or_shipped({});
  service.vocab = clip_vocab_or_shipped({});
  EXPECT_EQ(p.encoder->id(), ClipEncoder(service).id());
}

TEST(PerceptionOptionsTest, AVocabFileThatIsNotTheMergesListNamesTheFile) {
  PerceptionOptions options;
  options.kind = "clip";
  options.clip_vocab = kShipped / "LICENSE";
  const std::string error = usage_error(options);
  EXPECT_NE(error.find("--clip-vocab " + options.clip_vocab.string()), std::string::npos) << error;
  EXPECT_NE(error.find("not CLIP's BPE merges list"), std::string::npos) << error;
}

TEST(PerceptionOptionsTest, WeightsThatAreNotAModelOrDoNotFitNameTheFile) {
  PerceptionOptions options;
  options.kind = "clip";
  options.clip_weights = kShipped / "LICENSE";  // Not safetensors.
  EXPECT_NE(usage_error(options).find("--clip-weights " + options.clip_weights.string()),
            std::string::npos);
  // The tiny reference ViT's 32-wide text tower has no 64-wide head (openai's rule).
  options.clip_weights = kSharedClip + "tiny/vit.safetensors";
  const std::string error = usage_error(options);
  EXPECT_NE(error.find("--clip-weights " + options.clip_weights.string()), std::string::npos)
      << error;
  options.clip_weights = "/nonexistent/model.safetensors";
  EXPECT_NE(usage_error(options).find("/nonexistent/model.safetensors"), std::string::npos);
}

TEST(PerceptionOptionsTest, ParsesItsFlagsAndRejectsBadValues) {
  PerceptionOptions o;
  EXPECT_TRUE(parse_perception_flag("--perception", "clip", o));
  EXPECT_EQ(o.kind, "clip");
  EXPECT_TRUE(parse_perception_flag("--clip-weights", "/m.safetensors", o));
  EXPECT_EQ(o.clip_weights, "/m.safetensors");
  EXPECT_TRUE(parse_perception_flag("--clip-vocab", "/v.txt.gz", o));
  EXPECT_TRUE(parse_perception_flag("--clip-threads", "2", o));
  EXPECT_EQ(o.clip_threads, 2);
  EXPECT_TRUE(parse_perception_flag("--clip-min-peak", "0.25", o));
  EXPECT_DOUBLE_EQ(o.clip_min_peak_similarity, 0.25);
  EXPECT_FALSE(parse_perception_flag("--encoder", "clip", o));
  EXPECT_THROW(parse_perception_flag("--perception", "resnet", o), UsageError);
  EXPECT_THROW(parse_perception_flag("--clip-threads", "0", o), UsageError);
  EXPECT_THROW(parse_perception_flag("--clip-min-peak", "1.5", o), UsageError);
}

}  // namespace
}  // namespace vlpg::server
