#include "core/perception/clip/clip_ops.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vlpg {
namespace {

// apply(Linear) takes a register-blocked path for up to 16 rows and Eigen's GEMM above; both
// must equal the plain product for any shape, odd column counts and widths included.
TEST(ClipOpsTest, LinearMatchesThePlainProductForAnyShape) {
  for (const int rows : {1, 2, 3, 4, 5, 7, 9, 16, 17, 50}) {
    for (const auto& [in, out] : {std::pair{37, 11}, std::pair{64, 96}, std::pair{5, 1}}) {
      for (const int threads : {1, 2}) {
        const Linear linear{RowMatrix::Random(out, in), Eigen::RowVectorXf::Random(out)};
        const RowMatrix x = RowMatrix::Random(rows, in);
        const RowMatrix expected = (x * linear.weight.transpose()).rowwise() + linear.bias;
        const RowMatrix actual = apply(linear, x, threads);
        EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), 1e-5f)
            << rows << " rows, " << in << " in, " << out << " out, " << threads << " threads";
      }
    }
  }
}

TEST(ClipOpsTest, CausalAttentionIgnoresLaterTokens) {
  const RowMatrix q = RowMatrix::Random(5, 8), k = RowMatrix::Random(5, 8);
  const RowMatrix v = RowMatrix::Random(5, 8);
  const RowMatrix full = multi_head_attention(q, k, v, 2, true, 1);
  const RowMatrix prefix =
      multi_head_attention(q.topRows(3), k.topRows(3), v.topRows(3), 2, true, 1);
  EXPECT_LE((full.topRows(3) - prefix).cwiseAbs().maxCoeff(), 1e-6f);
  // The first token attends to itself only.
  EXPECT_LE((full.row(0) - v.row(0)).cwiseAbs().maxCoeff(), 1e-6f);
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
