// CLIP's forward pass at the published shapes with random weights (built in memory, no file):
// ViT-B/32 and RN50 at 224 x 224, one image and one text, on 1 and 2 threads, and the MaskCLIP
// detector on a 224 x 224 frame with its time relative to one plain image encoding; batches of
// 1 to 8 frames. CPU times are the whole process's (all threads of a pass).
// Targets (issue 8): <= 120 ms per image, <= 10 ms per text on one core.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <initializer_list>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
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
// padding kernel / 2, with ReLU, in Winograd form if range(5). Reports GFLOP/s of the direct
// convolution's 2 FLOP per multiply-add (so Winograd's fewer products show as a higher rate).
void BM_Conv(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const int in = static_cast<int>(state.range(1));
  const int out = static_cast<int>(state.range(2));
  const int kernel = static_cast<int>(state.range(3));
  const int stride = static_cast<int>(state.range(4));
  const RowMatrix weight = RowMatrix::Random(out, kernel * kernel * in);
  const Conv2d conv =
      make_conv(weight, Eigen::RowVectorXf::Random(out), in, kernel, stride, kernel / 2,
                resolve_clip_simd_level(SimdLevel::kAuto), state.range(5) != 0);
  const FeatureMap x{side, side, RowMatrix::Random(side * side, in)};
  ClipThreadPool pool(1);
  for (auto _ : state) benchmark::DoNotOptimize(apply(conv, x, pool, true));
  const double out_side = (side + 2 * (kernel / 2) - kernel) / stride + 1;
  const double flop = 2.0 * out_side * out_side * out * kernel * kernel * in;
  state.counters["GFLOPs"] =
      benchmark::Counter(flop * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

// RN50's image tower stage by stage, the per-layer side of ORT's node profile
// (server/tools/clip_peer_bench/ort_profile.mjs): every convolution, pooling and projection of
// the pass in its order, each with weights of its own (so they stream from memory as in a pass:
// 150 MB, more than the L3), on one thread. Reports the median thread CPU ms per iteration of
// each stage (stem, layer1..4, attnpool), of each Bottleneck convolution kind over the network
// (conv1 1x1, conv2 3x3, conv3 1x1 + shortcut, downsample 1x1, pool), of each kind per stage
// ("layer2.conv2") and of the stem's three convolutions ("stem.conv1").
class ResNetStages {
 public:
  explicit ResNetStages(SimdLevel level) : level_(level) {
    // As ClipModifiedResNet builds them: 3x3 stride-1 convolutions in Winograd form from
    // kWinogradMinSide on.
    stem_ = {conv(3, 32, 3, 2, 112), conv(32, 32, 3, 1, 112), conv(32, 64, 3, 1, 112)};
    int inplanes = 64;
    int side = 56;
    for (int stage = 0; stage < 4; ++stage) {
      const int planes = 64 << stage;
      for (int i = 0; i < kLayers[stage]; ++i) {
        Block block{conv(inplanes, planes, 1, 1, side), conv(planes, planes, 3, 1, side),
                    conv(planes, 4 * planes, 1, 1, side), stage > 0 && i == 0 ? 2 : 1,
                    std::nullopt};
        if (i == 0) block.downsample = conv(inplanes, 4 * planes, 1, 1, side);
        side /= block.stride;
        blocks_[stage].push_back(std::move(block));
        inplanes = 4 * planes;
      }
    }
    for (Linear* linear : {&q_, &k_, &v_}) *linear = projection(2048, 2048);
    c_ = projection(2048, 1024);
  }

  // One pass over 'image'; adds each part's thread CPU seconds to 'seconds'.
  void run(const FeatureMap& image, ClipThreadPool& pool, std::map<std::string, double>& seconds) {
    FeatureMap x = image;
    for (std::size_t i = 0; i < stem_.size(); ++i) {
      timed(seconds, {"stem", "stem.conv" + std::to_string(i + 1)},
            [&] { x = apply(stem_[i], x, pool, true); });
    }
    timed(seconds, {"stem", "pool"}, [&] { x = average_pool(x, 2); });
    for (int stage = 0; stage < 4; ++stage) {
      const std::string name = "layer" + std::to_string(stage + 1);
      for (const Block& b : blocks_[stage]) {
        FeatureMap out;
        timed(seconds, {name, "conv1", name + ".conv1"},
              [&] { out = apply(b.conv1, x, pool, true); });
        timed(seconds, {name, "conv2", name + ".conv2"},
              [&] { out = apply(b.conv2, out, pool, true); });
        timed(seconds, {name, "pool", name + ".pool"}, [&] {
          if (b.stride > 1) out = average_pool(out, b.stride);
          if (b.stride > 1) x = average_pool(x, b.stride);
        });
        // The identity shortcut is 'x' itself, as in ClipModifiedResNet::forward.
        FeatureMap shortcut;
        if (b.downsample) {
          timed(seconds, {name, "downsample", name + ".downsample"},
                [&] { shortcut = apply(*b.downsample, x, pool); });
        } else {
          shortcut = std::move(x);
        }
        timed(seconds, {name, "conv3", name + ".conv3"},
              [&] { x = apply_residual_relu(b.conv3, out, std::move(shortcut), pool); });
      }
    }
    timed(seconds, {"attnpool"}, [&] {
      RowMatrix tokens(1 + x.pixels.rows(), x.pixels.cols());
      tokens.row(0) = x.pixels.colwise().mean();
      tokens.bottomRows(x.pixels.rows()) = x.pixels;
      const RowMatrix pooled =
          multi_head_attention(apply(q_, tokens.topRows(1), pool), apply(k_, tokens, pool),
                               apply(v_, tokens, pool), 32, false, pool, level_);
      benchmark::DoNotOptimize(apply(c_, pooled, pool));
    });
  }

 private:
  static constexpr std::array<int, 4> kLayers = {3, 4, 6, 3};
  struct Block {
    Conv2d conv1, conv2, conv3;
    int stride;
    std::optional<Conv2d> downsample;
  };

  static double thread_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
  }
  template <typename Fn>
  static void timed(std::map<std::string, double>& seconds,
                    std::initializer_list<std::string> names, Fn fn) {
    const double t0 = thread_seconds();
    fn();
    const double elapsed = thread_seconds() - t0;
    for (const std::string& name : names) seconds[name] += elapsed;
  }
  // A convolution over a 'side' px image.
  Conv2d conv(int in, int out, int kernel, int stride, int side) const {
    const RowMatrix weight =
        RowMatrix::Random(out, kernel * kernel * in) / static_cast<float>(kernel * kernel * in);
    const bool winograd = kernel == 3 && stride == 1 && side >= kWinogradMinSide;
    return make_conv(weight, Eigen::RowVectorXf::Random(out) * 0.1f, in, kernel, stride, kernel / 2,
                     level_, winograd);
  }
  Linear projection(int in, int out) const {
    const RowMatrix weight = RowMatrix::Random(out, in) / static_cast<float>(in);
    return Linear{PackedMatrix(weight, level_), Eigen::RowVectorXf::Random(out) * 0.1f};
  }

  SimdLevel level_;
  std::vector<Conv2d> stem_;
  std::array<std::vector<Block>, 4> blocks_;
  Linear q_, k_, v_, c_;
};

void BM_ResNetStages(benchmark::State& state) {
  ResNetStages net(resolve_clip_simd_level(SimdLevel::kAuto));
  const FeatureMap image{224, 224, RowMatrix::Random(224 * 224, 3)};
  ClipThreadPool pool(1);
  std::map<std::string, std::vector<double>> samples;
  for (auto _ : state) {
    std::map<std::string, double> seconds;
    net.run(image, pool, seconds);
    for (const auto& [name, s] : seconds) samples[name].push_back(s);
  }
  for (auto& [name, s] : samples) {
    std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
    state.counters[name + "_ms"] = s[s.size() / 2] * 1e3;
  }
}

BENCHMARK(BM_Conv)
    ->ArgNames({"side", "in", "out", "k", "s", "wino"})
    ->Args({224, 3, 32, 3, 2, 0})
    ->ArgsProduct({{112}, {32}, {32, 64}, {3}, {1}, {0, 1}})
    ->ArgsProduct({{56}, {64}, {64}, {3}, {1}, {0, 1}})
    ->ArgsProduct({{56, 28}, {128}, {128}, {3}, {1}, {0, 1}})
    ->ArgsProduct({{28, 14}, {256}, {256}, {3}, {1}, {0, 1}})
    ->ArgsProduct({{14, 7}, {512}, {512}, {3}, {1}, {0, 1}})
    ->Args({56, 64, 256, 1, 1, 0})
    ->Args({56, 256, 64, 1, 1, 0})
    ->Args({28, 512, 128, 1, 1, 0})
    ->Args({14, 1024, 256, 1, 1, 0})
    ->Args({7, 2048, 512, 1, 1, 0})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ResNetStages)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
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
