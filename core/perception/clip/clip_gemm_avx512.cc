// The AVX-512 GEMM tile. Compiled for generic x86-64 with per-function target attributes and
// only called after a run-time CPU check, so the binary still runs on older CPUs.
#include <immintrin.h>

#include <cstdint>

#include "core/perception/clip/clip_gemm_kernels.h"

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

template <int kRows>
VLPG_TARGET_AVX512 void tile_rows(const GemmTile& t) {
  __m512 acc[kRows][2];
  for (int r = 0; r < kRows; ++r) acc[r][0] = acc[r][1] = _mm512_setzero_ps();
  const float* b = t.panel;
  const float* a = t.a;
  for (int k = 0; k < t.depth; ++k, b += kGemmPanelColumns, ++a) {
    const __m512 b0 = _mm512_load_ps(b);
    const __m512 b1 = _mm512_load_ps(b + 16);
    for (int r = 0; r < kRows; ++r) {
      const __m512 av = _mm512_set1_ps(a[r * t.a_stride]);
      acc[r][0] = _mm512_fmadd_ps(av, b0, acc[r][0]);
      acc[r][1] = _mm512_fmadd_ps(av, b1, acc[r][1]);
    }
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
      // The masked form: GCC 12 warns that _mm512_max_ps's internal undefined source may be used.
      if (t.relu) value = _mm512_mask_max_ps(value, 0xFFFF, value, _mm512_setzero_ps());
      _mm512_mask_storeu_ps(c, mask, value);
    }
  }
}

void avx512_tile(const GemmTile& t) {
  with_rows<kMaxRows>(t.rows, [&]<int kRows>() { tile_rows<kRows>(t); });
}

}  // namespace

namespace simd_internal {
GemmKernel avx512_gemm_kernel() { return {&avx512_tile, kMaxRows}; }
}  // namespace simd_internal

}  // namespace vlpg
