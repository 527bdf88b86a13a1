#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_GEMM_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_GEMM_H_

#include <Eigen/Core>
#include <cstddef>
#include <memory>

#include "core/graph/simd_level.h"
#include "core/perception/clip/clip_gemm_kernels.h"

namespace vlpg {

// Activations: one row per token (or pixel), one column per channel.
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The left operand of a GEMM without a copy: A(r, k) = data[r * row_stride + (k / segment_depth)
// * segment_stride + k % segment_depth]. A matrix is one segment (segment_depth == cols). A 3x3
// convolution over a zero-padded channels-last image is three (one per kernel row): output pixel
// r's three taps of a kernel row are 3 x channels consecutive floats from input pixel r on, and
// the next kernel row starts one padded image row later. So no im2col matrix is written.
struct GemmInput {
  const float* data = nullptr;
  std::size_t row_stride = 0;  // Floats between rows.
  int rows = 0;
  int segment_depth = 0;           // Depth (k) per segment; divides PackedMatrix::in().
  std::size_t segment_stride = 0;  // Floats between the starts of consecutive segments.

  // The rows x cols matrix 'x' as one segment.
  static GemmInput of(const RowMatrix& x);
};

// The left operand of a convolution read through row pointers, without an im2col copy: row r,
// tap s is the 'channels' floats at rows[r * taps + s] (an input pixel, or zeros where the tap
// falls outside the image), so A(r, k) = rows[r * taps + k / channels][k % channels].
struct IndirectInput {
  const float* const* rows = nullptr;
  int row_count = 0;
  int taps = 0;
  int channels = 0;  // taps * channels == PackedMatrix::in().
};

// What the GEMM does with each finished output value before it stores it.
struct GemmEpilogue {
  const float* bias = nullptr;                // out() values added to the columns; nullptr: none.
  Activation activation = Activation::kNone;  // After the bias.
  bool accumulate = false;  // y += x * w^T (a residual already in y) instead of y =.
};

// A weight matrix (out x in, nn.Linear's layout) converted once into the layout the GEMM tiles
// read: panels of kGemmPanelColumns output rows, each stored k-major (32 values per input
// channel, zero-padded past 'out'), so a tile streams its weights contiguously. Holds the
// kernel of the SIMD level it was built for. The weights live here only (no other copy), in
// transparent huge pages where the kernel grants them (fewer page faults at load, fewer TLB
// misses in the kernels). Copies share the immutable values.
class PackedMatrix {
 public:
  PackedMatrix() = default;
  // Any strided view of an out x in matrix (a transpose or a mapped tensor, without a copy).
  using StridedWeights =
      Eigen::Ref<const RowMatrix, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>;

  // Packs 'weight' for 'level' (resolved: not kAuto).
  PackedMatrix(const StridedWeights& weight, SimdLevel level);

  int out() const { return out_; }
  int in() const { return in_; }
  SimdLevel level() const { return level_; }
  // The weight matrix back in nn.Linear's layout (tests, and models that slice their weights).
  RowMatrix unpacked() const;

  // y.middleCols(begin, end - begin) = x * weight.middleRows(begin, end - begin)^T, where 'y'
  // has out() columns and 'x' in() columns.
  void multiply(const RowMatrix& x, int begin, int end, RowMatrix& y) const;
  // The same for any input view: columns [begin, end) of the x.rows x out() row-major matrix at
  // 'y' (rows 'y_stride' floats apart).
  // 'epilogue' applies to those columns.
  void multiply(const GemmInput& x, int begin, int end, float* y, std::size_t y_stride,
                const GemmEpilogue& epilogue = {}) const;
  // The same for a convolution's taps: a depth block holds whole taps (or a slice of one tap's
  // channels past kDepthBlock), so a tile keeps its accumulators across the taps.
  void multiply(const IndirectInput& x, int begin, int end, float* y, std::size_t y_stride,
                const GemmEpilogue& epilogue = {}) const;

 private:
  const float* panel(int p) const {
    return data_.get() + static_cast<std::size_t>(p) * in_ * kGemmPanelColumns;
  }

  int out_ = 0;
  int in_ = 0;
  SimdLevel level_ = SimdLevel::kScalar;
  GemmKernel kernel_;
  std::shared_ptr<const float[]> data_;
};

// The SIMD level CLIP's kernels run at for 'requested': kAuto reads the environment variable
// VLPG_SIMD (scalar, avx2 or avx512) and otherwise takes the best level of this CPU. Throws
// std::invalid_argument naming the level when VLPG_SIMD is not one of those names or the CPU
// cannot execute the level asked for.
SimdLevel resolve_clip_simd_level(SimdLevel requested);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_GEMM_H_
