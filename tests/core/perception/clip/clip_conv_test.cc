#include "core/perception/clip/clip_conv.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vlpg {
namespace {

// The convolution by its definition: 'weight' is out x (ky, kx, in), zero padding.
RowMatrix naive_convolution(const RowMatrix& weight, const Eigen::RowVectorXf& bias,
                            const Conv2d& conv, const FeatureMap& x, int out_height,
                            int out_width) {
  RowMatrix y(out_height * out_width, weight.rows());
  for (int oy = 0; oy < out_height; ++oy) {
    for (int ox = 0; ox < out_width; ++ox) {
      Eigen::RowVectorXf sum = bias;
      for (int ky = 0; ky < conv.kernel; ++ky) {
        for (int kx = 0; kx < conv.kernel; ++kx) {
          const int iy = oy * conv.stride - conv.padding + ky;
          const int ix = ox * conv.stride - conv.padding + kx;
          if (iy < 0 || iy >= x.height || ix < 0 || ix >= x.width) continue;
          const int tap = (ky * conv.kernel + kx) * conv.in;
          sum += x.pixels.row(iy * x.width + ix) * weight.middleCols(tap, conv.in).transpose();
        }
      }
      y.row(oy * out_width + ox) = sum;
    }
  }
  return y;
}

struct Shape {
  int height, width, in, out, kernel, stride, padding;
};

std::string describe(const Shape& s, SimdLevel level, int threads, bool winograd = false) {
  return std::string(simd_level_name(level)) + (winograd ? ", winograd" : "") + ": " +
         std::to_string(s.height) + "x" + std::to_string(s.width) + "x" + std::to_string(s.in) +
         " -> " + std::to_string(s.out) + ", kernel " + std::to_string(s.kernel) + " stride " +
         std::to_string(s.stride) + " padding " + std::to_string(s.padding) + ", " +
         std::to_string(threads) + " threads";
}

// Every path of apply(Conv2d) (1x1 as a plain GEMM, the rest as an indirect GEMM over the taps,
// 3x3 stride 1 padding 1 also in Winograd form) equals the definition on every kernel this CPU
// can run: odd sizes (Winograd tiles past the edge), channel counts off the tile and panel
// widths, more channels than a depth block (one tap cut into slices), fewer (several taps per
// block), stride 2, and images narrower than the kernel's reach.
TEST(ClipConvTest, EveryPathMatchesTheDefinition) {
  const Shape shapes[] = {
      {20, 18, 8, 5, 3, 1, 1},    {17, 33, 13, 40, 3, 1, 1}, {32, 32, 100, 33, 3, 1, 1},
      {16, 16, 300, 64, 3, 1, 1}, {7, 7, 64, 70, 3, 1, 1},   {12, 40, 9, 20, 5, 1, 2},
      {21, 19, 3, 16, 3, 2, 1},   {9, 11, 40, 96, 1, 1, 0},  {18, 36, 16, 7, 3, 1, 0},
      {14, 14, 520, 40, 3, 1, 1}, {3, 2, 24, 33, 3, 1, 1},   {10, 9, 70, 64, 3, 2, 1},
      {6, 5, 32, 32, 1, 2, 0}};
  std::vector<std::pair<Shape, bool>> cases;
  for (const Shape& s : shapes) {
    cases.emplace_back(s, false);
    if (s.kernel == 3 && s.stride == 1 && s.padding == 1) cases.emplace_back(s, true);
  }
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    for (const auto& [s, winograd] : cases) {
      const int taps = s.kernel * s.kernel;
      const RowMatrix weight = RowMatrix::Random(s.out, taps * s.in);
      const Eigen::RowVectorXf bias = Eigen::RowVectorXf::Random(s.out);
      const Conv2d conv =
          make_conv(weight, bias, s.in, s.kernel, s.stride, s.padding, level, winograd);
      const FeatureMap x{s.height, s.width, RowMatrix::Random(s.height * s.width, s.in)};
      for (const int threads : {1, 2}) {
        ClipThreadPool pool(threads);
        const FeatureMap y = apply(conv, x, pool);
        const int out_height = (s.height + 2 * s.padding - s.kernel) / s.stride + 1;
        const int out_width = (s.width + 2 * s.padding - s.kernel) / s.stride + 1;
        ASSERT_EQ(y.height, out_height) << describe(s, level, threads, winograd);
        ASSERT_EQ(y.width, out_width) << describe(s, level, threads, winograd);
        const RowMatrix expected = naive_convolution(weight, bias, conv, x, out_height, out_width);
        // float32 rounding of taps * in products of values in [-1, 1], in another order.
        const float tolerance = 1e-5f + 1e-7f * static_cast<float>(taps * s.in);
        EXPECT_LE((y.pixels - expected).cwiseAbs().maxCoeff(), tolerance)
            << describe(s, level, threads, winograd);
        const FeatureMap rectified = apply(conv, x, pool, true);
        EXPECT_LE((rectified.pixels - expected.cwiseMax(0.0f)).cwiseAbs().maxCoeff(), tolerance)
            << "relu, " << describe(s, level, threads, winograd);
      }
    }
  }
}

// The Winograd path gives the same values on every kernel this CPU has (the transforms are the
// same additions; only the 16 GEMMs differ), for RN50-like channel counts on one and two threads.
TEST(ClipConvTest, WinogradAgreesAcrossKernels) {
  const RowMatrix weight = RowMatrix::Random(96, 9 * 72) / 24.0f;
  const Eigen::RowVectorXf bias = Eigen::RowVectorXf::Random(96);
  const FeatureMap x{15, 13, RowMatrix::Random(15 * 13, 72)};
  ClipThreadPool one(1);
  const FeatureMap reference =
      apply(make_conv(weight, bias, 72, 3, 1, 1, SimdLevel::kScalar, true), x, one, true);
  for (const SimdLevel level : {SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    const Conv2d conv = make_conv(weight, bias, 72, 3, 1, 1, level, true);
    for (const int threads : {1, 2}) {
      ClipThreadPool pool(threads);
      EXPECT_LE((apply(conv, x, pool, true).pixels - reference.pixels).cwiseAbs().maxCoeff(), 1e-5f)
          << simd_level_name(level) << ", " << threads << " threads";
    }
  }
}

// Winograd's F(2x2, 3x3) is for 3x3 stride-1 padding-1 convolutions; any other is refused with
// its values named, not run wrong.
TEST(ClipConvTest, WinogradRefusesOtherConvolutions) {
  const RowMatrix weight = RowMatrix::Random(8, 9 * 4);
  const Eigen::RowVectorXf bias = Eigen::RowVectorXf::Zero(8);
  EXPECT_THROW(make_conv(weight, bias, 4, 3, 2, 1, SimdLevel::kScalar, true),
               std::invalid_argument);
  EXPECT_THROW(make_conv(weight, bias, 4, 3, 1, 0, SimdLevel::kScalar, true),
               std::invalid_argument);
  EXPECT_THROW(make_conv(RowMatrix::Random(8, 4), bias, 4, 1, 1, 0, SimdLevel::kScalar, true),
               std::invalid_argument);
}

// A Bottleneck's last step in one pass: max(residual + conv(x), 0), with more channels than a
// depth block and output columns off the panel width.
TEST(ClipConvTest, ResidualReluAddsTheShortcutBeforeTheRelu) {
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    for (const auto& [in, out] : {std::pair{300, 40}, std::pair{16, 64}, std::pair{1, 3}}) {
      const RowMatrix weight = RowMatrix::Random(out, in);
      const Conv2d conv = make_conv(weight, Eigen::RowVectorXf::Random(out), in, 1, 1, 0, level);
      const FeatureMap x{5, 7, RowMatrix::Random(35, in)};
      const FeatureMap residual{5, 7, RowMatrix::Random(35, out)};
      const RowMatrix expected =
          ((x.pixels * weight.transpose()).rowwise() + conv.linear.bias + residual.pixels)
              .cwiseMax(0.0f);
      for (const int threads : {1, 2}) {
        ClipThreadPool pool(threads);
        const FeatureMap y = apply_residual_relu(conv, x, residual, pool);
        EXPECT_LE((y.pixels - expected).cwiseAbs().maxCoeff(),
                  1e-5f + 1e-7f * static_cast<float>(in))
            << simd_level_name(level) << ": " << in << " -> " << out << ", " << threads
            << " threads";
      }
    }
  }
}

}  // namespace
}  // namespace vlpg
