#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_GEMM_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_GEMM_H_

#include <Eigen/Core>

#include "core/graph/simd_aligned_allocator.h"
#include "core/graph/simd_level.h"
#include "core/perception/clip/clip_gemm_kernels.h"

namespace vlpg {

// Activations: one row per token (or pixel), one column per channel.
using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A weight matrix (out x in, nn.Linear's layout) converted once into the layout the GEMM tiles
// read: panels of kGemmPanelColumns output rows, each stored k-major (32 values per input
// channel, zero-padded past 'out'), so a tile streams its weights contiguously. Holds the
// kernel of the SIMD level it was built for. The weights live here only (no other copy).
class PackedMatrix {
 public:
  PackedMatrix() = default;
  // Packs 'weight' for 'level' (resolved: not kAuto).
  PackedMatrix(const Eigen::Ref<const RowMatrix>& weight, SimdLevel level);

  int out() const { return out_; }
  int in() const { return in_; }
  SimdLevel level() const { return level_; }
  // The weight matrix back in nn.Linear's layout (tests, and models that slice their weights).
  RowMatrix unpacked() const;

  // y.middleCols(begin, end - begin) = x * weight.middleRows(begin, end - begin)^T, where 'y'
  // has out() columns and 'x' in() columns.
  void multiply(const RowMatrix& x, int begin, int end, RowMatrix& y) const;

 private:
  const float* panel(int p) const {
    return data_.data() + static_cast<size_t>(p) * in_ * kGemmPanelColumns;
  }

  int out_ = 0;
  int in_ = 0;
  SimdLevel level_ = SimdLevel::kScalar;
  GemmKernel kernel_;
  SimdVector<float> data_;
};

// The SIMD level CLIP's kernels run at for 'requested': kAuto reads the environment variable
// VLPG_SIMD (scalar, avx2 or avx512) and otherwise takes the best level of this CPU. Throws
// std::invalid_argument naming the level when VLPG_SIMD is not one of those names or the CPU
// cannot execute the level asked for.
SimdLevel resolve_clip_simd_level(SimdLevel requested);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_GEMM_H_
