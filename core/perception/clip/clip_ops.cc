#include "core/perception/clip/clip_ops.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

namespace vlpg {
namespace {

constexpr float kLayerNormEpsilon = 1e-5f;  // nn.LayerNorm's default, as CLIP uses it.
constexpr float kQuickGeluFactor = 1.702f;  // CLIP's QuickGELU: x * sigmoid(1.702 x).
constexpr int kMinColumnsPerThread = 32;    // Below this a thread costs more than it saves.
// Up to this many rows a GEMM spends more time packing the weights than multiplying (the text
// tower runs ~7 tokens), so the weights are streamed once through a register-blocked kernel
// (AVX and wider: 4 weight rows x 4 tokens of accumulators) or, with 128-bit SIMD, through
// matrix-vector products over cache-sized weight blocks; both measured faster than the GEMM.
constexpr int kMaxRowsForSmallBatch = 16;
constexpr int kKernelWeightRows = 4;
constexpr int kKernelTokens = 4;
constexpr int kGemvBlockRows = 32;

// Eigen's SIMD packet of floats for the target ISA. Its vector type carries attributes that GCC
// warns about when it becomes a template argument, as Eigen itself does in its system headers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"
using Packet = Eigen::internal::packet_traits<float>::type;
constexpr int kPacketSize = Eigen::internal::packet_traits<float>::size;
constexpr bool kUseKernel = kPacketSize >= 8;  // 16 accumulators need 32 or 16 wide registers.

// y(t0 + t, o + r) = x.row(t0 + t) . weight.row(o + r) for t < kTokens, r < kKernelWeightRows.
template <int kTokens>
void small_batch_kernel(const RowMatrix& x, const RowMatrix& weight, int t0, int o, RowMatrix& y) {
  namespace ei = Eigen::internal;
  const auto in = static_cast<int>(weight.cols());
  Packet acc[kKernelWeightRows][kTokens];
  for (auto& row : acc) {
    for (Packet& a : row) a = ei::pset1<Packet>(0.0f);
  }
  int k = 0;
  for (; k + kPacketSize <= in; k += kPacketSize) {
    Packet w[kKernelWeightRows];
    for (int r = 0; r < kKernelWeightRows; ++r) w[r] = ei::ploadu<Packet>(&weight(o + r, k));
    for (int t = 0; t < kTokens; ++t) {
      const Packet xv = ei::ploadu<Packet>(&x(t0 + t, k));
      for (int r = 0; r < kKernelWeightRows; ++r) acc[r][t] = ei::pmadd(w[r], xv, acc[r][t]);
    }
  }
  for (int r = 0; r < kKernelWeightRows; ++r) {
    for (int t = 0; t < kTokens; ++t) {
      float sum = ei::predux(acc[r][t]);
      for (int kk = k; kk < in; ++kk) sum += weight(o + r, kk) * x(t0 + t, kk);
      y(t0 + t, o + r) = sum;
    }
  }
}

// The kernel over all rows of 'x' for weight rows [o, o + kKernelWeightRows).
void small_batch_rows(const RowMatrix& x, const RowMatrix& weight, int o, RowMatrix& y) {
  const auto rows = static_cast<int>(x.rows());
  for (int t0 = 0; t0 < rows; t0 += kKernelTokens) {
    switch (std::min(kKernelTokens, rows - t0)) {
      case 1:
        small_batch_kernel<1>(x, weight, t0, o, y);
        break;
      case 2:
        small_batch_kernel<2>(x, weight, t0, o, y);
        break;
      case 3:
        small_batch_kernel<3>(x, weight, t0, o, y);
        break;
      default:
        small_batch_kernel<kKernelTokens>(x, weight, t0, o, y);
        break;
    }
  }
}
#pragma GCC diagnostic pop

// y.middleCols(begin, end - begin) = x * weight.middleRows(begin, end - begin)^T.
void multiply_columns(const RowMatrix& x, const RowMatrix& weight, int begin, int end,
                      RowMatrix& y) {
  if (x.rows() > kMaxRowsForSmallBatch) {
    y.middleCols(begin, end - begin).noalias() =
        x * weight.middleRows(begin, end - begin).transpose();
    return;
  }
  int o = begin;
  if (kUseKernel) {
    for (; o + kKernelWeightRows <= end; o += kKernelWeightRows) small_batch_rows(x, weight, o, y);
  }
  for (; o < end; o += kGemvBlockRows) {  // Without the kernel, or its last < 4 rows.
    const int n = std::min(kGemvBlockRows, end - o);
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      y.row(r).segment(o, n).transpose().noalias() = weight.middleRows(o, n) * x.row(r).transpose();
    }
  }
}

int64_t element_count(const TensorView& tensor) {
  return static_cast<int64_t>(tensor.values.size());
}

void check_size(const TensorMap& weights, const std::string& name, int64_t expected) {
  const int64_t actual = element_count(weights.at(name));
  if (actual != expected) {
    throw SafetensorsError(SafetensorsError::Reason::kShapeMismatch,
                           weights.source() + ": tensor '" + name + "' has " +
                               std::to_string(actual) + " values, expected " +
                               std::to_string(expected));
  }
}

}  // namespace

void parallel_for(int num_threads, int count, const std::function<void(int, int)>& fn) {
  const int chunks = std::max(1, std::min(num_threads, count));
  if (chunks == 1) {
    fn(0, count);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(chunks - 1);
  for (int c = 1; c < chunks; ++c) {
    workers.emplace_back(fn, count * c / chunks, count * (c + 1) / chunks);
  }
  fn(0, count / chunks);
  for (std::thread& worker : workers) worker.join();
}

RowMatrix apply(const Linear& linear, const RowMatrix& x, int num_threads) {
  const auto out = static_cast<int>(linear.weight.rows());
  RowMatrix y(x.rows(), out);
  const int threads = std::min(num_threads, std::max(1, out / kMinColumnsPerThread));
  parallel_for(threads, out, [&](int begin, int end) {
    const int n = end - begin;
    multiply_columns(x, linear.weight, begin, end, y);
    if (linear.bias.size() > 0) y.middleCols(begin, n).rowwise() += linear.bias.segment(begin, n);
  });
  return y;
}

RowMatrix apply(const LayerNorm& norm, const RowMatrix& x) {
  RowMatrix y(x.rows(), x.cols());
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const float mean = x.row(r).mean();
    const Eigen::RowVectorXf centred = x.row(r).array() - mean;
    const float variance = centred.squaredNorm() / static_cast<float>(x.cols());
    y.row(r) =
        (centred / std::sqrt(variance + kLayerNormEpsilon)).cwiseProduct(norm.weight) + norm.bias;
  }
  return y;
}

void quick_gelu(RowMatrix& x) {
  x.array() = x.array() / (1.0f + (-kQuickGeluFactor * x.array()).exp());
}

RowMatrix multi_head_attention(const Eigen::Ref<const RowMatrix>& q,
                               const Eigen::Ref<const RowMatrix>& k,
                               const Eigen::Ref<const RowMatrix>& v, int heads, bool causal,
                               int num_threads) {
  const auto width = static_cast<int>(q.cols());
  const int head_width = width / heads;
  const float scale = 1.0f / std::sqrt(static_cast<float>(head_width));
  RowMatrix out(q.rows(), width);
  parallel_for(num_threads, heads, [&](int begin, int end) {
    for (int h = begin; h < end; ++h) {
      const int c0 = h * head_width;
      RowMatrix scores =
          (q.middleCols(c0, head_width) * scale) * k.middleCols(c0, head_width).transpose();
      if (causal) {
        for (Eigen::Index i = 0; i < scores.rows(); ++i) {
          for (Eigen::Index j = i + 1; j < scores.cols(); ++j) {
            scores(i, j) = -std::numeric_limits<float>::infinity();
          }
        }
      }
      for (Eigen::Index i = 0; i < scores.rows(); ++i) {
        scores.row(i).array() = (scores.row(i).array() - scores.row(i).maxCoeff()).exp();
        scores.row(i) /= scores.row(i).sum();
      }
      out.middleCols(c0, head_width).noalias() = scores * v.middleCols(c0, head_width);
    }
  });
  return out;
}

RowMatrix load_matrix(const TensorMap& weights, const std::string& name, int rows, int cols) {
  check_size(weights, name, int64_t{rows} * cols);
  RowMatrix matrix = Eigen::Map<const RowMatrix>(weights.at(name).values.data(), rows, cols);
  weights.release(name);
  return matrix;
}

Eigen::RowVectorXf load_vector(const TensorMap& weights, const std::string& name, int size) {
  check_size(weights, name, size);
  Eigen::RowVectorXf vector =
      Eigen::Map<const Eigen::RowVectorXf>(weights.at(name).values.data(), size);
  weights.release(name);
  return vector;
}

Linear load_linear(const TensorMap& weights, const std::string& prefix, int in, int out,
                   bool with_bias) {
  Linear linear;
  linear.weight = load_matrix(weights, prefix + ".weight", out, in);
  if (with_bias) linear.bias = load_vector(weights, prefix + ".bias", out);
  return linear;
}

LayerNorm load_layer_norm(const TensorMap& weights, const std::string& prefix, int width) {
  return LayerNorm{load_vector(weights, prefix + ".weight", width),
                   load_vector(weights, prefix + ".bias", width)};
}

}  // namespace vlpg
