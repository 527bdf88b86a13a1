// CLIP's tokenizer: the prompts the service sends ("A photo of <object>"), a long text cut to 77
// ids, and the one-off load of the merges list; then CLIP's preprocessing of a camera frame.
// One thread. The tokenizer keeps no cache, so every call runs the full BPE.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/perception/clip/clip_preprocess.h"
#include "core/perception/clip/clip_tokenizer.h"

namespace vlpg {
namespace {

const std::filesystem::path kMerges =
    std::filesystem::path(VLPG_SHARED_DIR) / "clip" / "bpe_simple_vocab_16e6.txt.gz";

const ClipTokenizer& tokenizer() {
  static const ClipTokenizer loaded = ClipTokenizer::load(kMerges);
  return loaded;
}

void BM_TokenizePrompts(benchmark::State& state) {
  const std::vector<std::string> prompts = {
      "A photo of a stove",      "A photo of bedside lamp",   "A photo of Buddha statue",
      "A photo of a bar stool.", "A photo of a refrigerator", "A photo of a kitchen cabinet"};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tokenizer().tokenize(prompts[i++ % prompts.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TokenizePrompts);

void BM_TokenizeLongText(benchmark::State& state) {
  std::string text;
  for (int i = 0; i < 10; ++i)
    text += "The quick brown fox jumps over the lazy dog near the stove. ";
  for (auto _ : state) benchmark::DoNotOptimize(tokenizer().tokenize(text));
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_TokenizeLongText);

void BM_LoadMerges(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(ClipTokenizer::load(kMerges));
}
BENCHMARK(BM_LoadMerges)->Unit(benchmark::kMillisecond);

// CLIP's preprocessing of a 640x480 camera frame for a 224 tower.
void BM_PreprocessFrame(benchmark::State& state) {
  cv::Mat frame(480, 640, CV_8UC3);
  cv::randu(frame, 0, 256);
  for (auto _ : state) benchmark::DoNotOptimize(clip_preprocess(frame, 224));
}
BENCHMARK(BM_PreprocessFrame)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vlpg

BENCHMARK_MAIN();
