#include "core/perception/clip/clip_ops.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/perception/clip/clip_activation.h"

namespace vlpg {
namespace {

constexpr float kLayerNormEpsilon = 1e-5f;  // nn.LayerNorm's default, as CLIP uses it.
constexpr int kMinColumnsPerThread = 32;    // Below this a thread costs more than it saves.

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

void parallel_for(ClipThreadPool& pool, int count, const std::function<void(int, int)>& fn,
                  int max_chunks) {
  const int chunks = std::max(1, std::min({pool.size(), count, max_chunks}));
  if (chunks == 1) {
    fn(0, count);
    return;
  }
  pool.run(chunks, [&](int c) { fn(count * c / chunks, count * (c + 1) / chunks); });
}

void parallel_panels(ClipThreadPool& pool, int out, const std::function<void(int, int)>& fn) {
  // Threads take whole panels, so no two write the same cache lines.
  const int panels = (out + kGemmPanelColumns - 1) / kGemmPanelColumns;
  parallel_for(
      pool, panels,
      [&](int first_panel, int end_panel) {
        fn(first_panel * kGemmPanelColumns, std::min(out, end_panel * kGemmPanelColumns));
      },
      std::max(1, out / kMinColumnsPerThread));
}

void gemm(const PackedMatrix& weight, const GemmInput& x, const GemmEpilogue& epilogue, float* y,
          std::size_t y_stride, ClipThreadPool& pool) {
  parallel_panels(pool, weight.out(), [&](int begin, int end) {
    weight.multiply(x, begin, end, y, y_stride, epilogue);
  });
}

RowMatrix apply(const Linear& linear, const RowMatrix& x, ClipThreadPool& pool,
                Activation activation) {
  RowMatrix y(x.rows(), linear.weight.out());
  gemm(linear.weight, GemmInput::of(x), epilogue_of(linear, activation), y.data(),
       static_cast<std::size_t>(y.cols()), pool);
  return y;
}

GemmEpilogue epilogue_of(const Linear& linear, Activation activation) {
  return GemmEpilogue{linear.bias.size() > 0 ? linear.bias.data() : nullptr, activation, false};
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
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = quick_gelu(x.data()[i]);
}

RowMatrix multi_head_attention(const Eigen::Ref<const RowMatrix>& q,
                               const Eigen::Ref<const RowMatrix>& k,
                               const Eigen::Ref<const RowMatrix>& v, int heads, bool causal,
                               ClipThreadPool& pool, SimdLevel level) {
  const auto width = static_cast<int>(q.cols());
  const int head_width = width / heads;
  const float scale = 1.0f / std::sqrt(static_cast<float>(head_width));
  const auto queries = static_cast<int>(q.rows());
  const auto keys = static_cast<int>(k.rows());
  RowMatrix out(queries, width);
  // Both products run on the GEMM tiles: a head's keys and values are packed as the weights
  // (a few KB), the queries and the attention weights are the rows.
  parallel_for(pool, heads, [&](int begin, int end) {
    RowMatrix scores(queries, keys);
    for (int h = begin; h < end; ++h) {
      const int c0 = h * head_width;
      const PackedMatrix packed_keys(k.middleCols(c0, head_width), level);
      packed_keys.multiply(GemmInput{q.data() + c0, static_cast<std::size_t>(q.outerStride()),
                                     queries, head_width, 0},
                           0, keys, scores.data(), static_cast<std::size_t>(keys));
      for (int i = 0; i < queries; ++i) {
        // softmax(scale * s) = exp(scale * (s - max s)) / sum; causal: keys 0..i only.
        const int visible = causal ? std::min(i + 1, keys) : keys;
        auto row = scores.row(i);
        const float max = row.head(visible).maxCoeff();
        row.head(visible) = ((row.head(visible).array() - max) * scale).exp();
        row.head(visible) /= row.head(visible).sum();
        row.tail(keys - visible).setZero();
      }
      const PackedMatrix packed_values(v.middleCols(c0, head_width).transpose(), level);
      packed_values.multiply(
          GemmInput{scores.data(), static_cast<std::size_t>(keys), queries, keys, 0}, 0, head_width,
          out.data() + c0, static_cast<std::size_t>(width));
    }
  });
  return out;
}

RowMatrix load_matrix(const TensorMap& weights, const std::string& name, int rows, int cols) {
  check_size(weights, name, int64_t{rows} * cols);
  weights.populate(name);
  RowMatrix matrix = Eigen::Map<const RowMatrix>(weights.at(name).values.data(), rows, cols);
  weights.release(name);
  return matrix;
}

PackedMatrix load_packed(const TensorMap& weights, const std::string& name, int rows, int cols,
                         SimdLevel simd, bool transpose) {
  check_size(weights, name, int64_t{rows} * cols);
  weights.populate(name);
  const Eigen::Map<const RowMatrix> matrix(weights.at(name).values.data(), rows, cols);
  PackedMatrix packed =
      transpose ? PackedMatrix(matrix.transpose(), simd) : PackedMatrix(matrix, simd);
  weights.release(name);
  return packed;
}

std::shared_ptr<const float> share_matrix(const TensorMap& weights, const std::string& name,
                                          int rows, int cols) {
  check_size(weights, name, int64_t{rows} * cols);
  return weights.share(name);
}

Eigen::RowVectorXf load_vector(const TensorMap& weights, const std::string& name, int size) {
  check_size(weights, name, size);
  weights.populate(name);
  Eigen::RowVectorXf vector =
      Eigen::Map<const Eigen::RowVectorXf>(weights.at(name).values.data(), size);
  weights.release(name);
  return vector;
}

Linear load_linear(const TensorMap& weights, const std::string& prefix, int in, int out,
                   SimdLevel simd, bool with_bias) {
  Linear linear;
  linear.weight = load_packed(weights, prefix + ".weight", out, in, simd);
  if (with_bias) linear.bias = load_vector(weights, prefix + ".bias", out);
  return linear;
}

LayerNorm load_layer_norm(const TensorMap& weights, const std::string& prefix, int width) {
  return LayerNorm{load_vector(weights, prefix + ".weight", width),
                   load_vector(weights, prefix + ".bias", width)};
}

}  // namespace vlpg
