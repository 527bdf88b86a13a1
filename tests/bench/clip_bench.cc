// CLIP's forward pass at the published shapes with random weights (built in memory, no file):
// ViT-B/32 and RN50 at 224 x 224, one image and one text, on 1 and 2 threads, and the MaskCLIP
// detector on a 224 x 224 frame with its time relative to one plain image encoding; batches of
// 1 to 8 frames. CPU times are the whole process's (all threads of a pass).
// Targets (issue 8): <= 120 ms per image, <= 10 ms per text on one core.
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/perception/clip/clip_conv.h"
#include "core/perception/clip/clip_detector.h"
#include "core/perception/clip/clip_encoder.h"
#include "tests/core/perception/clip/clip_test_weights.h"

namespace vlpg {
namespace {

enum Arch { kVitB32 = 0, kRN50 = 1 };

// One encoder per (architecture, threads), built on first use and kept for the run.
std::shared_ptr<const ClipEncoder> encoder(Arch arch, int threads) {
  static std::map<std::pair<Arch, int>, std::shared_ptr<const ClipEncoder>> cache;
  auto& slot = cache[{arch, threads}];
  if (!slot) {
    const TensorMap weights =
        arch == kVitB32 ? testing::random_vit_weights() : testing::random_resnet_weights();
    slot = std::make_shared<const ClipEncoder>(
        ClipModel(weights, {threads, 0}),
        ClipTokenizer::load(std::string(VLPG_SHARED_DIR) + "/clip/bpe_simple_vocab_16e6.txt.gz"),
        0);
  }
  return slot;
}

ClipImage random_image(int resolution) {
  cv::Mat values(1, 3 * resolution * resolution, CV_32F);
  cv::randn(values, 0.0, 1.0);
  return ClipImage{resolution, std::vector<float>(values.begin<float>(), values.end<float>())};
}

void BM_EncodeImage(benchmark::State& state) {
  const auto clip = encoder(static_cast<Arch>(state.range(0)), static_cast<int>(state.range(1)));
  const ClipImage image = random_image(clip->model().config().image_resolution);
  for (auto _ : state) benchmark::DoNotOptimize(clip->model().encode_image(image));
}

// encode_images of range(2) frames in one call; divide by the frames for the time per frame (a ViT
// stacks the frames' tokens in each GEMM: one pass over the weights for up to 7 frames; a ResNet
// runs them one by one).
void BM_EncodeImages(benchmark::State& state) {
  const auto clip = encoder(static_cast<Arch>(state.range(0)), static_cast<int>(state.range(1)));
  const std::vector<ClipImage> images(static_cast<size_t>(state.range(2)),
                                      random_image(clip->model().config().image_resolution));
  for (auto _ : state) benchmark::DoNotOptimize(clip->model().encode_images(images));
}

// range(2): 0 for a short prompt ("a photo of a stove.", 7 tokens), 1 for all 77 positions.
void BM_EncodeText(benchmark::State& state) {
  const auto clip = encoder(static_cast<Arch>(state.range(0)), static_cast<int>(state.range(1)));
  std::string text = "a photo of a stove.";
  if (state.range(2) == 1) {
    for (int i = 0; i < 80; ++i) text += " stove";
  }
  const std::vector<int> tokens = clip->tokenizer().tokenize(text);
  for (auto _ : state) benchmark::DoNotOptimize(clip->model().encode_text(tokens));
}

void BM_Detect(benchmark::State& state) {
  const auto clip = encoder(static_cast<Arch>(state.range(0)), static_cast<int>(state.range(1)));
  const ClipDetector detector(clip, {});
  cv::Mat frame(224, 224, CV_8UC3);
  cv::randu(frame, cv::Scalar::all(0), cv::Scalar::all(255));
  const ClipImage image = random_image(clip->model().config().image_resolution);
  using Clock = std::chrono::steady_clock;
  constexpr int kReferenceRuns = 5;
  const auto start = Clock::now();
  for (int i = 0; i < kReferenceRuns; ++i)
    benchmark::DoNotOptimize(clip->model().encode_image(image));
  const double encode_seconds =
      std::chrono::duration<double>(Clock::now() - start).count() / kReferenceRuns;
  double detect_seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(detector.detect(frame, "stove"));
    detect_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  state.counters["encode_ms"] = encode_seconds * 1e3;
  state.counters["detect_over_encode"] =
      detect_seconds / static_cast<double>(state.iterations()) / encode_seconds;
}

// One of RN50's convolutions alone, at the SIMD level this CPU picks (or VLPG_SIMD): a
// range(0) x range(0) image of range(1) channels to range(2), kernel range(3), stride range(4),
// padding kernel / 2, with ReLU. Reports GFLOP/s (2 per multiply-add).
void BM_Conv(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const int in = static_cast<int>(state.range(1));
  const int out = static_cast<int>(state.range(2));
  const int kernel = static_cast<int>(state.range(3));
  const int stride = static_cast<int>(state.range(4));
  const RowMatrix weight = RowMatrix::Random(out, kernel * kernel * in);
  const Conv2d conv{{PackedMatrix(weight, resolve_clip_simd_level(SimdLevel::kAuto)),
                     Eigen::RowVectorXf::Random(out)},
                    in,
                    kernel,
                    stride,
                    kernel / 2};
  const FeatureMap x{side, side, RowMatrix::Random(side * side, in)};
  ClipThreadPool pool(1);
  for (auto _ : state) benchmark::DoNotOptimize(apply(conv, x, pool, true));
  const double out_side = (side + 2 * (kernel / 2) - kernel) / stride + 1;
  const double flop = 2.0 * out_side * out_side * out * kernel * kernel * in;
  state.counters["GFLOPs"] =
      benchmark::Counter(flop * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_Conv)
    ->ArgNames({"side", "in", "out", "k", "s"})
    ->Args({224, 3, 32, 3, 2})
    ->Args({112, 32, 32, 3, 1})
    ->Args({112, 32, 64, 3, 1})
    ->Args({56, 64, 64, 3, 1})
    ->Args({56, 128, 128, 3, 1})
    ->Args({28, 128, 128, 3, 1})
    ->Args({28, 256, 256, 3, 1})
    ->Args({14, 256, 256, 3, 1})
    ->Args({14, 512, 512, 3, 1})
    ->Args({7, 512, 512, 3, 1})
    ->Args({56, 64, 256, 1, 1})
    ->Args({56, 256, 64, 1, 1})
    ->Args({28, 512, 128, 1, 1})
    ->Args({14, 1024, 256, 1, 1})
    ->Args({7, 2048, 512, 1, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EncodeImage)
    ->ArgNames({"rn50", "threads"})
    ->ArgsProduct({{kVitB32, kRN50}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_EncodeImages)
    ->ArgNames({"rn50", "threads", "frames"})
    ->ArgsProduct({{kVitB32, kRN50}, {1}, {1, 2, 4, 6, 8}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_EncodeText)
    ->ArgNames({"rn50", "threads", "full77"})
    ->ArgsProduct({{kVitB32, kRN50}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_Detect)
    ->ArgNames({"rn50", "threads"})
    ->ArgsProduct({{kVitB32, kRN50}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace vlpg

BENCHMARK_MAIN();
