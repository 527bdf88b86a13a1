#include "core/perception/clip/clip_conv.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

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

std::string describe(const Shape& s, SimdLevel level, int threads) {
  return std::string(simd_level_name(level)) + ": " + std::to_string(s.height) + "x" +
         std::to_string(s.width) + "x" + std::to_string(s.in) + " -> " + std::to_string(s.out) +
         ", kernel " + std::to_string(s.kernel) + " stride " + std::to_string(s.stride) +
         " padding " + std::to_string(s.padding) + ", " + std::to_string(threads) + " threads";
}

// Both paths of apply(Conv2d) (1x1 as a plain GEMM, the rest as an indirect GEMM over the taps)
// equal the definition on every kernel this CPU can run: odd sizes, channel counts off the tile
// and panel widths, more channels than a depth block (one tap cut into slices), fewer (several
// taps per block), stride 2, and images narrower than the kernel's reach.
TEST(ClipConvTest, EveryPathMatchesTheDefinition) {
  const Shape shapes[] = {
      {20, 18, 8, 5, 3, 1, 1},    {17, 33, 13, 40, 3, 1, 1}, {32, 32, 100, 33, 3, 1, 1},
      {16, 16, 300, 64, 3, 1, 1}, {7, 7, 64, 70, 3, 1, 1},   {12, 40, 9, 20, 5, 1, 2},
      {21, 19, 3, 16, 3, 2, 1},   {9, 11, 40, 96, 1, 1, 0},  {18, 36, 16, 7, 3, 1, 0},
      {14, 14, 520, 40, 3, 1, 1}, {3, 2, 24, 33, 3, 1, 1},   {10, 9, 70, 64, 3, 2, 1},
      {6, 5, 32, 32, 1, 2, 0}};
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    for (const Shape& s : shapes) {
      const int taps = s.kernel * s.kernel;
      const RowMatrix weight = RowMatrix::Random(s.out, taps * s.in);
      const Eigen::RowVectorXf bias = Eigen::RowVectorXf::Random(s.out);
      const Conv2d conv{{PackedMatrix(weight, level), bias}, s.in, s.kernel, s.stride, s.padding};
      const FeatureMap x{s.height, s.width, RowMatrix::Random(s.height * s.width, s.in)};
      for (const int threads : {1, 2}) {
        ClipThreadPool pool(threads);
        const FeatureMap y = apply(conv, x, pool);
        const int out_height = (s.height + 2 * s.padding - s.kernel) / s.stride + 1;
        const int out_width = (s.width + 2 * s.padding - s.kernel) / s.stride + 1;
        ASSERT_EQ(y.height, out_height) << describe(s, level, threads);
        ASSERT_EQ(y.width, out_width) << describe(s, level, threads);
        const RowMatrix expected = naive_convolution(weight, bias, conv, x, out_height, out_width);
        // float32 rounding of taps * in products of values in [-1, 1], in another order.
        const float tolerance = 1e-5f + 1e-7f * static_cast<float>(taps * s.in);
        EXPECT_LE((y.pixels - expected).cwiseAbs().maxCoeff(), tolerance)
            << describe(s, level, threads);
        const FeatureMap rectified = apply(conv, x, pool, true);
        EXPECT_LE((rectified.pixels - expected.cwiseMax(0.0f)).cwiseAbs().maxCoeff(), tolerance)
            << "relu, " << describe(s, level, threads);
      }
    }
  }
}

// A Bottleneck's last step in one pass: max(residual + conv(x), 0), with more channels than a
// depth block and output columns off the panel width.
TEST(ClipConvTest, ResidualReluAddsTheShortcutBeforeTheRelu) {
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    for (const auto& [in, out] : {std::pair{300, 40}, std::pair{16, 64}, std::pair{1, 3}}) {
      const RowMatrix weight = RowMatrix::Random(out, in);
      const Conv2d conv{
          {PackedMatrix(weight, level), Eigen::RowVectorXf::Random(out)}, in, 1, 1, 0};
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
