// The AVX2 + FMA GEMM tile. Compiled for generic x86-64 with per-function target attributes and
// only called after a run-time CPU check, so the binary still runs on older CPUs.
#include <immintrin.h>

#include "core/perception/clip/clip_activation.h"
#include "core/perception/clip/clip_gemm_kernels.h"
#include "core/perception/clip/clip_winograd_kernels.h"

#define VLPG_TARGET_AVX2 __attribute__((target("avx2,fma")))

namespace vlpg {
namespace {

// A panel is four registers wide; it is run as two halves of 16 columns, each 6 rows x 2
// registers of accumulators (12) + 2 panel loads + 1 broadcast = 15 of the 16 ymm registers:
// the 6 x 16 tile of BLIS's Haswell kernel, 12 independent FMA chains.
constexpr int kMaxRows = 6;
constexpr int kHalf = 16;

// The lane mask of columns [first, first + count) of the 8 columns starting at 'base'.
VLPG_TARGET_AVX2 inline __m256i column_mask(int base, int first, int count) {
  const __m256i lanes =
      _mm256_add_epi32(_mm256_set1_epi32(base), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  const __m256i lo = _mm256_cmpgt_epi32(lanes, _mm256_set1_epi32(first - 1));
  const __m256i hi = _mm256_cmpgt_epi32(_mm256_set1_epi32(first + count), lanes);
  return _mm256_and_si256(lo, hi);
}

// exp(x) to about 1 ulp on [-88.4, 88.4] (clamped outside): Cephes' expf, as Eigen evaluates it.
VLPG_TARGET_AVX2 inline __m256 vector_exp(__m256 x) {
  using E = ExpConstants;
  x = _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(-E::kMax)), _mm256_set1_ps(E::kMax));
  const __m256 n =
      _mm256_floor_ps(_mm256_fmadd_ps(x, _mm256_set1_ps(E::kLog2e), _mm256_set1_ps(0.5f)));
  x = _mm256_fnmadd_ps(n, _mm256_set1_ps(E::kLn2Hi), x);
  x = _mm256_fnmadd_ps(n, _mm256_set1_ps(E::kLn2Lo), x);
  __m256 p = _mm256_set1_ps(E::kP[0]);
  for (int i = 1; i < 6; ++i) p = _mm256_fmadd_ps(p, x, _mm256_set1_ps(E::kP[i]));
  p = _mm256_fmadd_ps(p, _mm256_mul_ps(x, x), _mm256_add_ps(x, _mm256_set1_ps(1.0f)));
  // 2^n from the exponent bits; n >= -127 after the clamp, so the biased exponent is >= 0.
  const __m256i bits =
      _mm256_slli_epi32(_mm256_add_epi32(_mm256_cvtps_epi32(n), _mm256_set1_epi32(127)), 23);
  return _mm256_mul_ps(p, _mm256_castsi256_ps(bits));
}

VLPG_TARGET_AVX2 inline __m256 quick_gelu(__m256 x) {
  const __m256 e = vector_exp(_mm256_mul_ps(x, _mm256_set1_ps(-kQuickGeluFactor)));
  return _mm256_div_ps(x, _mm256_add_ps(e, _mm256_set1_ps(1.0f)));
}

template <int kRows>
VLPG_TARGET_AVX2 inline void accumulate_rows(const float* a, std::size_t a_stride, const float* b,
                                             int depth, __m256 (&acc)[kRows][2]) {
  for (int k = 0; k < depth; ++k, b += kGemmPanelColumns, ++a) {
    const __m256 b0 = _mm256_load_ps(b);
    const __m256 b1 = _mm256_load_ps(b + 8);
    for (int r = 0; r < kRows; ++r) {
      const __m256 av = _mm256_broadcast_ss(a + r * a_stride);
      acc[r][0] = _mm256_fmadd_ps(av, b0, acc[r][0]);
      acc[r][1] = _mm256_fmadd_ps(av, b1, acc[r][1]);
    }
  }
}

// The taps of a convolution through the tile's row pointers (GemmTile::indirection).
template <int kRows>
VLPG_TARGET_AVX2 inline void accumulate_taps(const GemmTile& t, const float* b,
                                             __m256 (&acc)[kRows][2]) {
  for (int s = 0; s < t.taps; ++s, b += static_cast<std::size_t>(t.depth) * kGemmPanelColumns) {
    const float* a[kRows];
    for (int r = 0; r < kRows; ++r) a[r] = t.indirection[r * t.indirection_stride + s] + t.channel;
    for (int k = 0; k < t.depth; ++k) {
      const __m256 b0 = _mm256_load_ps(b + k * kGemmPanelColumns);
      const __m256 b1 = _mm256_load_ps(b + k * kGemmPanelColumns + 8);
      for (int r = 0; r < kRows; ++r) {
        const __m256 av = _mm256_broadcast_ss(a[r] + k);
        acc[r][0] = _mm256_fmadd_ps(av, b0, acc[r][0]);
        acc[r][1] = _mm256_fmadd_ps(av, b1, acc[r][1]);
      }
    }
  }
}

template <int kRows>
VLPG_TARGET_AVX2 void half_tile(const GemmTile& t, int half) {
  __m256 acc[kRows][2];
  for (int r = 0; r < kRows; ++r) acc[r][0] = acc[r][1] = _mm256_setzero_ps();
  if (t.indirection != nullptr) {
    accumulate_taps<kRows>(t, t.panel + half * kHalf, acc);
  } else {
    accumulate_rows<kRows>(t.a, t.a_stride, t.panel + half * kHalf, t.depth, acc);
  }
  for (int v = 0; v < 2; ++v) {
    const int base = half * kHalf + v * 8;
    if (t.first >= base + 8 || t.first + t.count <= base) continue;
    const bool whole = t.first <= base && t.first + t.count >= base + 8;
    const __m256i mask = column_mask(base, t.first, t.count);
    const __m256 bias =
        t.bias != nullptr ? _mm256_maskload_ps(t.bias + base, mask) : _mm256_setzero_ps();
    for (int r = 0; r < kRows; ++r) {
      float* c = t.c + r * t.c_stride + base;
      __m256 value = _mm256_add_ps(acc[r][v], bias);
      if (whole) {
        if (t.accumulate) value = _mm256_add_ps(value, _mm256_loadu_ps(c));
      } else {
        if (t.accumulate) value = _mm256_add_ps(value, _mm256_maskload_ps(c, mask));
      }
      if (t.activation == Activation::kRelu) value = _mm256_max_ps(value, _mm256_setzero_ps());
      if (t.activation == Activation::kQuickGelu) value = quick_gelu(value);
      if (whole) {
        _mm256_storeu_ps(c, value);
      } else {
        _mm256_maskstore_ps(c, mask, value);
      }
    }
  }
}

template <int kRows>
VLPG_TARGET_AVX2 void tile_rows(const GemmTile& t) {
  for (int half = 0; half < 2; ++half) {
    if (t.first < (half + 1) * kHalf && t.first + t.count > half * kHalf) half_tile<kRows>(t, half);
  }
}

void avx2_tile(const GemmTile& t) {
  with_rows<kMaxRows>(t.rows, [&]<int kRows>() { tile_rows<kRows>(t); });
}

// Winograd's transforms on 8 channels at a time.
using WinogradVector = float __attribute__((vector_size(32)));

VLPG_TARGET_AVX2 void avx2_winograd_input(const float* const* patch, int channels,
                                          float* const* points) {
  winograd_internal::transform_input<WinogradVector>(patch, channels, points);
}

VLPG_TARGET_AVX2 void avx2_winograd_output(const float* const* points, const float* bias,
                                           int channels, bool relu, float* const* pixels) {
  winograd_internal::transform_output<WinogradVector>(points, bias, channels, relu, pixels);
}

}  // namespace

namespace simd_internal {
GemmKernel avx2_gemm_kernel() { return {&avx2_tile, kMaxRows}; }
WinogradKernel avx2_winograd_kernel() { return {&avx2_winograd_input, &avx2_winograd_output}; }
}  // namespace simd_internal

}  // namespace vlpg
