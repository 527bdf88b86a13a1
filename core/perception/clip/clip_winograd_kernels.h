#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_WINOGRAD_KERNELS_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_WINOGRAD_KERNELS_H_

// The transforms of Winograd's F(2x2, 3x3) for one tile, written once over a GCC vector type of
// any width and instantiated by each instruction set's file inside its target-attributed
// functions (clip_gemm_avx512.cc, _avx2.cc, _scalar.cc), where they are inlined and compiled for
// that set. Additions only: every width gives the same values.

#include <cstring>

namespace vlpg::winograd_internal {

// Loads and stores of a V at any alignment (by reference: no vector crosses a call boundary,
// so the generic ABI never sees a vector wider than it knows).
template <typename V>
[[gnu::always_inline]] inline void load(V& v, const float* p) {
  std::memcpy(&v, p, sizeof(V));
}
template <typename V>
[[gnu::always_inline]] inline void store(float* p, const V& v) {
  std::memcpy(p, &v, sizeof(V));
}

// Column 'j' of a 4x4 tile of rows (row-major pointers), at value 'c' of each.
template <typename V>
[[gnu::always_inline]] inline void load_column(V (&x)[4], const float* const* rows, int j, int c) {
  for (int i = 0; i < 4; ++i) load(x[i], rows[i * 4 + j] + c);
}

// V = B^T d B, B^T = [1 0 -1 0; 0 1 1 0; 0 -1 1 0; 0 1 0 -1], on channels [c, c + lanes of V).
template <typename V>
[[gnu::always_inline]] inline void input_channels(const float* const* d, int c, float* const* v) {
  V t[4][4];
  for (int j = 0; j < 4; ++j) {
    V x[4];
    load_column(x, d, j, c);
    t[0][j] = x[0] - x[2];
    t[1][j] = x[1] + x[2];
    t[2][j] = x[2] - x[1];
    t[3][j] = x[1] - x[3];
  }
  for (int i = 0; i < 4; ++i) {
    const V v0 = t[i][0] - t[i][2];
    store(v[i * 4 + 0] + c, v0);
    const V v1 = t[i][1] + t[i][2];
    store(v[i * 4 + 1] + c, v1);
    const V v2 = t[i][2] - t[i][1];
    store(v[i * 4 + 2] + c, v2);
    const V v3 = t[i][1] - t[i][3];
    store(v[i * 4 + 3] + c, v3);
  }
}

// The input transform of one tile: 'd' its 16 patch pixels (row-major), 'v' the 16 points'
// rows; 'channels' values each. V is the vector type, float the remainder.
template <typename V>
[[gnu::always_inline]] inline void transform_input(const float* const* d, int channels,
                                                   float* const* v) {
  constexpr int kLanes = static_cast<int>(sizeof(V) / sizeof(float));
  int c = 0;
  for (; c + kLanes <= channels; c += kLanes) input_channels<V>(d, c, v);
  for (; c < channels; ++c) input_channels<float>(d, c, v);
}

// Y = A^T M A + bias, A^T = [1 1 1 0; 0 1 -1 -1], then max(., 0) if 'relu', on channels
// [o, o + lanes of V); y[i * 2 + j] is output pixel (i, j), nullptr where it falls past the image.
template <typename V>
[[gnu::always_inline]] inline void output_channels(const float* const* m, const float* bias, int o,
                                                   bool relu, float* const* y) {
  V s[2][4];
  for (int b = 0; b < 4; ++b) {
    V x[4];
    load_column(x, m, b, o);
    s[0][b] = x[0] + x[1] + x[2];
    s[1][b] = x[1] - x[2] - x[3];
  }
  V beta;
  load(beta, bias + o);
  const V zero = beta - beta;
  for (int i = 0; i < 2; ++i) {
    V value[2] = {s[i][0] + s[i][1] + s[i][2] + beta, s[i][1] - s[i][2] - s[i][3] + beta};
    for (int j = 0; j < 2; ++j) {
      if (y[i * 2 + j] == nullptr) continue;
      if (relu) value[j] = value[j] > zero ? value[j] : zero;
      store(y[i * 2 + j] + o, value[j]);
    }
  }
}

// The output transform of one tile: 'm' the 16 points' rows of it, 'y' its 2x2 output pixels.
template <typename V>
[[gnu::always_inline]] inline void transform_output(const float* const* m, const float* bias,
                                                    int channels, bool relu, float* const* y) {
  constexpr int kLanes = static_cast<int>(sizeof(V) / sizeof(float));
  int o = 0;
  for (; o + kLanes <= channels; o += kLanes) output_channels<V>(m, bias, o, relu, y);
  for (; o < channels; ++o) output_channels<float>(m, bias, o, relu, y);
}

}  // namespace vlpg::winograd_internal

namespace vlpg {

// The transforms of one instruction set (transform_input, transform_output above).
struct WinogradKernel {
  void (*input)(const float* const* patch, int channels, float* const* points) = nullptr;
  void (*output)(const float* const* points, const float* bias, int channels, bool relu,
                 float* const* pixels) = nullptr;
};

namespace simd_internal {
WinogradKernel scalar_winograd_kernel();
WinogradKernel avx2_winograd_kernel();
WinogradKernel avx512_winograd_kernel();
}  // namespace simd_internal

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_WINOGRAD_KERNELS_H_
