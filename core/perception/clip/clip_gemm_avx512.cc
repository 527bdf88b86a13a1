// The AVX-512 GEMM tile. Compiled for generic x86-64 with per-function target attributes and
// only called after a run-time CPU check, so the binary still runs on older CPUs.
// GCC 12's AVX-512 intrinsics (max, min, scalef) pass an undefined vector as the masked-off
// source and then warn that it may be used uninitialized (GCC bug 105593, fixed in GCC 13).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop

#include <cstdint>

#include "core/perception/clip/clip_activation.h"
#include "core/perception/clip/clip_gemm_kernels.h"
#include "core/perception/clip/clip_winograd_kernels.h"

#define VLPG_TARGET_AVX512 __attribute__((target("avx512f,avx512bw,avx512vl,avx2,fma")))

namespace vlpg {
namespace {

// 12 rows x 2 registers of accumulators (24) + 2 panel loads + 1 broadcast = 27 of the 32 zmm
// registers: 24 independent FMA chains, 2 loads and 12 broadcasts per 24 FMAs.
constexpr int kMaxRows = 12;

// The lane mask of columns [first, first + count) among the 16 columns starting at 'base'.
VLPG_TARGET_AVX512 inline __mmask16 column_mask(int base, int first, int count) {
  const int lo = first > base ? first - base : 0;
  const int hi = first + count - base < 16 ? first + count - base : 16;
  if (hi <= lo) return 0;
  return static_cast<__mmask16>(((1u << hi) - 1u) & ~((1u << lo) - 1u));
}

// exp(x) to about 1 ulp on [-88.4, 88.4] (clamped outside): Cephes' expf, as Eigen evaluates it.
VLPG_TARGET_AVX512 inline __m512 vector_exp(__m512 x) {
  using E = ExpConstants;
  x = _mm512_min_ps(_mm512_max_ps(x, _mm512_set1_ps(-E::kMax)), _mm512_set1_ps(E::kMax));
  const __m512 n =
      _mm512_floor_ps(_mm512_fmadd_ps(x, _mm512_set1_ps(E::kLog2e), _mm512_set1_ps(0.5f)));
  x = _mm512_fnmadd_ps(n, _mm512_set1_ps(E::kLn2Hi), x);
  x = _mm512_fnmadd_ps(n, _mm512_set1_ps(E::kLn2Lo), x);
  __m512 p = _mm512_set1_ps(E::kP[0]);
  for (int i = 1; i < 6; ++i) p = _mm512_fmadd_ps(p, x, _mm512_set1_ps(E::kP[i]));
  p = _mm512_fmadd_ps(p, _mm512_mul_ps(x, x), _mm512_add_ps(x, _mm512_set1_ps(1.0f)));
  return _mm512_scalef_ps(p, n);
}

VLPG_TARGET_AVX512 inline __m512 quick_gelu(__m512 x) {
  const __m512 e = vector_exp(_mm512_mul_ps(x, _mm512_set1_ps(-kQuickGeluFactor)));
  return _mm512_div_ps(x, _mm512_add_ps(e, _mm512_set1_ps(1.0f)));
}

template <int kRows>
VLPG_TARGET_AVX512 inline void accumulate_rows(const float* a, std::size_t a_stride, const float* b,
                                               int depth, __m512 (&acc)[kRows][2]) {
  for (int k = 0; k < depth; ++k, b += kGemmPanelColumns, ++a) {
    const __m512 b0 = _mm512_load_ps(b);
    const __m512 b1 = _mm512_load_ps(b + 16);
    for (int r = 0; r < kRows; ++r) {
      const __m512 av = _mm512_set1_ps(a[r * a_stride]);
      acc[r][0] = _mm512_fmadd_ps(av, b0, acc[r][0]);
      acc[r][1] = _mm512_fmadd_ps(av, b1, acc[r][1]);
    }
  }
}

// The taps of a convolution through the tile's row pointers (GemmTile::indirection).
template <int kRows>
VLPG_TARGET_AVX512 inline void accumulate_taps(const GemmTile& t, __m512 (&acc)[kRows][2]) {
  const float* b = t.panel;
  for (int s = 0; s < t.taps; ++s, b += static_cast<std::size_t>(t.depth) * kGemmPanelColumns) {
    const float* a[kRows];
    for (int r = 0; r < kRows; ++r) a[r] = t.indirection[r * t.indirection_stride + s] + t.channel;
    for (int k = 0; k < t.depth; ++k) {
      const __m512 b0 = _mm512_load_ps(b + k * kGemmPanelColumns);
      const __m512 b1 = _mm512_load_ps(b + k * kGemmPanelColumns + 16);
      for (int r = 0; r < kRows; ++r) {
        const __m512 av = _mm512_set1_ps(a[r][k]);
        acc[r][0] = _mm512_fmadd_ps(av, b0, acc[r][0]);
        acc[r][1] = _mm512_fmadd_ps(av, b1, acc[r][1]);
      }
    }
  }
}

template <int kRows>
VLPG_TARGET_AVX512 void tile_rows(const GemmTile& t) {
  __m512 acc[kRows][2];
  for (int r = 0; r < kRows; ++r) acc[r][0] = acc[r][1] = _mm512_setzero_ps();
  if (t.indirection != nullptr) {
    accumulate_taps<kRows>(t, acc);
  } else {
    accumulate_rows<kRows>(t.a, t.a_stride, t.panel, t.depth, acc);
  }
  for (int v = 0; v < 2; ++v) {
    const __mmask16 mask = column_mask(16 * v, t.first, t.count);
    if (mask == 0) continue;
    const __m512 bias =
        t.bias != nullptr ? _mm512_maskz_loadu_ps(mask, t.bias + 16 * v) : _mm512_setzero_ps();
    for (int r = 0; r < kRows; ++r) {
      float* c = t.c + r * t.c_stride + 16 * v;
      __m512 value = _mm512_add_ps(acc[r][v], bias);
      if (t.accumulate) value = _mm512_add_ps(value, _mm512_maskz_loadu_ps(mask, c));
      if (t.activation == Activation::kRelu) value = _mm512_max_ps(value, _mm512_setzero_ps());
      if (t.activation == Activation::kQuickGelu) value = quick_gelu(value);
      _mm512_mask_storeu_ps(c, mask, value);
    }
  }
}

void avx512_tile(const GemmTile& t) {
  with_rows<kMaxRows>(t.rows, [&]<int kRows>() { tile_rows<kRows>(t); });
}

// Winograd's transforms on 16 channels at a time.
using WinogradVector = float __attribute__((vector_size(64)));

VLPG_TARGET_AVX512 void avx512_winograd_input(const float* const* patch, int channels,
                                              float* const* points) {
  winograd_internal::transform_input<WinogradVector>(patch, channels, points);
}

VLPG_TARGET_AVX512 void avx512_winograd_output(const float* const* points, const float* bias,
                                               int channels, bool relu, float* const* pixels) {
  winograd_internal::transform_output<WinogradVector>(points, bias, channels, relu, pixels);
}

}  // namespace

namespace simd_internal {
GemmKernel avx512_gemm_kernel() { return {&avx512_tile, kMaxRows}; }
WinogradKernel avx512_winograd_kernel() {
  return {&avx512_winograd_input, &avx512_winograd_output};
}
}  // namespace simd_internal

}  // namespace vlpg
