// The portable GEMM tile: plain C++ that the compiler vectorises for the baseline ISA (SSE2).
#include "core/perception/clip/clip_activation.h"
#include "core/perception/clip/clip_gemm_kernels.h"
#include "core/perception/clip/clip_winograd_kernels.h"

namespace vlpg {
namespace {

// Rows per tile: 4 x 32 accumulators stay in L1 and give the compiler independent chains.
constexpr int kMaxRows = 4;

void scalar_tile(const GemmTile& t) {
  float acc[kMaxRows][kGemmPanelColumns] = {};
  const int taps = t.indirection != nullptr ? t.taps : 1;
  for (int s = 0; s < taps; ++s) {
    for (int k = 0; k < t.depth; ++k) {
      const float* b = t.panel + (static_cast<std::size_t>(s) * t.depth + k) * kGemmPanelColumns;
      for (int r = 0; r < t.rows; ++r) {
        const float a = t.indirection != nullptr
                            ? t.indirection[r * t.indirection_stride + s][t.channel + k]
                            : t.a[r * t.a_stride + k];
        for (int j = 0; j < kGemmPanelColumns; ++j) acc[r][j] += a * b[j];
      }
    }
  }
  for (int r = 0; r < t.rows; ++r) {
    float* c = t.c + r * t.c_stride;
    for (int j = t.first; j < t.first + t.count; ++j) {
      float value = t.accumulate ? c[j] + acc[r][j] : acc[r][j];
      if (t.bias != nullptr) value += t.bias[j];
      if (t.activation == Activation::kRelu && value < 0.0f) value = 0.0f;
      if (t.activation == Activation::kQuickGelu) value = quick_gelu(value);
      c[j] = value;
    }
  }
}

// Winograd's transforms on 4 channels at a time.
using WinogradVector = float __attribute__((vector_size(16)));

void scalar_winograd_input(const float* const* patch, int channels, float* const* points) {
  winograd_internal::transform_input<WinogradVector>(patch, channels, points);
}

void scalar_winograd_output(const float* const* points, const float* bias, int channels, bool relu,
                            float* const* pixels) {
  winograd_internal::transform_output<WinogradVector>(points, bias, channels, relu, pixels);
}

}  // namespace

namespace simd_internal {
GemmKernel scalar_gemm_kernel() { return {&scalar_tile, kMaxRows}; }
WinogradKernel scalar_winograd_kernel() {
  return {&scalar_winograd_input, &scalar_winograd_output};
}
}  // namespace simd_internal

}  // namespace vlpg
