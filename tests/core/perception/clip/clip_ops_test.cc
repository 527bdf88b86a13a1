#include "core/perception/clip/clip_ops.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace vlpg {
namespace {

// apply(Linear) must equal the plain product for any shape (odd column counts and widths, more
// rows than a tile, more channels than a depth block) on every kernel this CPU can run.
TEST(ClipOpsTest, LinearMatchesThePlainProductForAnyShape) {
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    for (const int rows : {1, 2, 3, 4, 5, 7, 9, 13, 16, 17, 50, 100}) {
      for (const auto& [in, out] :
           {std::pair{37, 11}, std::pair{64, 96}, std::pair{5, 1}, std::pair{300, 70}}) {
        for (const int threads : {1, 2}) {
          ClipThreadPool pool(threads);
          const RowMatrix weight = RowMatrix::Random(out, in);
          const Linear linear{PackedMatrix(weight, level), Eigen::RowVectorXf::Random(out)};
          const RowMatrix x = RowMatrix::Random(rows, in);
          const RowMatrix expected = (x * weight.transpose()).rowwise() + linear.bias;
          const RowMatrix actual = apply(linear, x, pool);
          // float32 rounding of 'in' products of values in [-1, 1], in another order.
          const float tolerance = 1e-5f + 1e-7f * static_cast<float>(in);
          EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), tolerance)
              << simd_level_name(level) << ": " << rows << " rows, " << in << " in, " << out
              << " out, " << threads << " threads";
        }
      }
    }
  }
}

// A column range that starts and ends inside panels writes those columns and no others.
TEST(ClipOpsTest, PackedMultiplyWritesOnlyTheColumnsAsked) {
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    const RowMatrix weight = RowMatrix::Random(80, 19);
    const PackedMatrix packed(weight, level);
    EXPECT_EQ(packed.unpacked(), weight);
    const RowMatrix x = RowMatrix::Random(7, 19);
    RowMatrix y = RowMatrix::Constant(7, 80, 42.0f);
    packed.multiply(x, 5, 70, y);
    const RowMatrix expected = x * weight.middleRows(5, 65).transpose();
    EXPECT_LE((y.middleCols(5, 65) - expected).cwiseAbs().maxCoeff(), 1e-5f)
        << simd_level_name(level);
    EXPECT_TRUE((y.leftCols(5).array() == 42.0f).all()) << simd_level_name(level);
    EXPECT_TRUE((y.rightCols(10).array() == 42.0f).all()) << simd_level_name(level);
  }
}

// The activations of the GEMM's epilogue equal the separate passes on every kernel, QuickGELU
// (the tiles' own exp) to float rounding from -100 to 100, where exp(-1.702 x) overflows.
TEST(ClipOpsTest, EpilogueActivationsMatchTheSeparatePasses) {
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    const RowMatrix weight = RowMatrix::Random(45, 37);
    const Linear linear{PackedMatrix(weight, level), Eigen::RowVectorXf::Random(45)};
    RowMatrix x = RowMatrix::Random(19, 37);
    x.row(0) = 8.0f * weight.row(0);  // Output column 0: +-8 |w_0|^2, about +-100.
    x.row(1) = -8.0f * weight.row(0);
    ClipThreadPool one(1);
    ClipThreadPool two(2);
    const RowMatrix plain = apply(linear, x, one);
    RowMatrix gelu = plain;
    quick_gelu(gelu);
    const RowMatrix fused = apply(linear, x, one, Activation::kQuickGelu);
    const float max_difference =
        ((fused - gelu).array() / (1.0f + gelu.array().abs())).abs().maxCoeff();
    EXPECT_LE(max_difference, 1e-6f) << simd_level_name(level);
    EXPECT_GE(plain.cwiseAbs().maxCoeff(), 50.0f);
    EXPECT_EQ(apply(linear, x, two, Activation::kRelu), plain.cwiseMax(0.0f))
        << simd_level_name(level);
  }
}

// Attention by its definition, one head at a time.
RowMatrix naive_attention(const RowMatrix& q, const RowMatrix& k, const RowMatrix& v, int heads,
                          bool causal) {
  const auto head_width = static_cast<int>(q.cols()) / heads;
  RowMatrix out(q.rows(), q.cols());
  for (int h = 0; h < heads; ++h) {
    const int c0 = h * head_width;
    RowMatrix scores = q.middleCols(c0, head_width) * k.middleCols(c0, head_width).transpose() /
                       std::sqrt(static_cast<float>(head_width));
    for (Eigen::Index i = 0; i < scores.rows(); ++i) {
      for (Eigen::Index j = 0; j < scores.cols(); ++j) {
        scores(i, j) = causal && j > i ? 0.0f : std::exp(scores(i, j));
      }
      scores.row(i) /= scores.row(i).sum();
    }
    out.middleCols(c0, head_width) = scores * v.middleCols(c0, head_width);
  }
  return out;
}

// Every kernel reproduces the definition: keys off the tile and panel sizes, more queries than
// keys, three heads, causal and not, on 1 and 2 threads.
TEST(ClipOpsTest, AttentionMatchesTheDefinitionOnEveryKernel) {
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    for (const auto& [queries, keys] :
         {std::pair{50, 50}, std::pair{1, 50}, std::pair{77, 77}, std::pair{13, 5}}) {
      const RowMatrix q = RowMatrix::Random(queries, 60), k = RowMatrix::Random(keys, 60);
      const RowMatrix v = RowMatrix::Random(keys, 60);
      for (const bool causal : {false, true}) {
        if (causal && queries != keys) continue;
        const RowMatrix expected = naive_attention(q, k, v, 3, causal);
        for (const int threads : {1, 2}) {
          ClipThreadPool pool(threads);
          EXPECT_LE((multi_head_attention(q, k, v, 3, causal, pool, level) - expected)
                        .cwiseAbs()
                        .maxCoeff(),
                    1e-5f)
              << simd_level_name(level) << ": " << queries << " x " << keys << " causal " << causal
              << ", " << threads << " threads";
        }
      }
    }
  }
}

TEST(ClipOpsTest, CausalAttentionIgnoresLaterTokens) {
  for (const SimdLevel level : {SimdLevel::kScalar, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (!simd_level_supported(level)) continue;
    const RowMatrix q = RowMatrix::Random(5, 8), k = RowMatrix::Random(5, 8);
    const RowMatrix v = RowMatrix::Random(5, 8);
    ClipThreadPool pool(1);
    const RowMatrix full = multi_head_attention(q, k, v, 2, true, pool, level);
    const RowMatrix prefix =
        multi_head_attention(q.topRows(3), k.topRows(3), v.topRows(3), 2, true, pool, level);
    EXPECT_LE((full.topRows(3) - prefix).cwiseAbs().maxCoeff(), 1e-6f);
    // The first token attends to itself only.
    EXPECT_LE((full.row(0) - v.row(0)).cwiseAbs().maxCoeff(), 1e-6f);
  }
}

TEST(ClipOpsTest, LayerNormAndQuickGelu) {
  const LayerNorm norm{Eigen::RowVectorXf::Ones(4), Eigen::RowVectorXf::Zero(4)};
  RowMatrix x(1, 4);
  x << 1, 2, 3, 4;
  const RowMatrix y = apply(norm, x);
  EXPECT_NEAR(y.mean(), 0.0f, 1e-6f);
  EXPECT_NEAR(y.squaredNorm() / 4.0f, 1.0f, 1e-4f);
  RowMatrix g(1, 2);
  g << 0.0f, 1.0f;
  quick_gelu(g);
  EXPECT_FLOAT_EQ(g(0, 0), 0.0f);
  EXPECT_NEAR(g(0, 1), 1.0f / (1.0f + std::exp(-1.702f)), 1e-6f);
}

}  // namespace
}  // namespace vlpg
