#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_GEMM_KERNELS_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_GEMM_KERNELS_H_

#include <cstddef>
#include <utility>

#include "core/graph/simd_level.h"

namespace vlpg {

// The function a GEMM applies to each finished output value (after its bias).
enum class Activation {
  kNone,
  kRelu,       // max(x, 0).
  kQuickGelu,  // x * sigmoid(1.702 x), CLIP's QuickGELU.
};

// Output columns per packed weight panel: two AVX-512 registers, four AVX2 ones.
inline constexpr int kGemmPanelColumns = 32;

// One micro-tile of C = A * B with B packed: for r < rows and j in [first, first + count),
//   c[r * c_stride + j] (+)= sum_{k < depth} a[r * a_stride + k] * panel[k * kGemmPanelColumns + j]
// adding to c when 'accumulate', overwriting it otherwise, then adding bias[j] when 'bias' is
// not null (it points at the panel's column 0, as 'c' does) and applying 'activation': the
// last depth block of a tile finishes the layer, so its output is written once. Only columns
// [first, first + count) are read or written. rows <= GemmKernel::max_rows.
//
// With 'indirection' set (a convolution's taps, no im2col), A is read through row pointers
// instead of 'a': row r's k-th value is indirection[r * indirection_stride + k / depth][channel +
// k % depth] for k < taps * depth, so one tile sums 'taps' taps of 'depth' channels each with its
// accumulators held in registers across the taps.
struct GemmTile {
  const float* a;
  std::size_t a_stride;
  const float* panel;
  int depth;
  int rows;
  float* c;
  std::size_t c_stride;
  int first;
  int count;
  bool accumulate;
  const float* bias = nullptr;
  Activation activation = Activation::kNone;
  const float* const* indirection = nullptr;
  std::size_t indirection_stride = 0;  // Pointers between rows.
  int taps = 1;
  int channel = 0;  // The first value of each tap read.
};

using GemmTileKernel = void (*)(const GemmTile& tile);

// The tile kernel of one instruction set and the most rows it handles at once (its register
// budget: rows x 32 accumulators).
struct GemmKernel {
  GemmTileKernel tile = nullptr;
  int max_rows = 0;
};

// Calls fn.template operator()<R>() with R == rows, for 1 <= rows <= kMaxRows: the tiles are
// compiled once per row count, so that the accumulators live in registers.
template <int kMaxRows, typename Fn>
inline void with_rows(int rows, Fn&& fn) {
  [&]<int... R>(std::integer_sequence<int, R...>) {
    (void)((rows == R + 1 ? (fn.template operator()<R + 1>(), true) : false) || ...);
  }
  (std::make_integer_sequence<int, kMaxRows>{});
}

// The kernel of 'level' (not kAuto); the caller checked simd_level_supported(level).
GemmKernel gemm_kernel(SimdLevel level);

namespace simd_internal {
GemmKernel scalar_gemm_kernel();
GemmKernel avx2_gemm_kernel();
GemmKernel avx512_gemm_kernel();
}  // namespace simd_internal

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_GEMM_KERNELS_H_
