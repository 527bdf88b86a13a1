#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_WINOGRAD_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_WINOGRAD_H_

#include <array>

#include "core/perception/clip/clip_ops.h"
#include "core/perception/clip/clip_winograd_kernels.h"

namespace vlpg {

// Output pixels per Winograd tile side, and input pixels per tile side: F(2x2, 3x3) reads a 4x4
// input patch (stride 2) to produce 2x2 outputs.
inline constexpr int kWinogradOutput = 2;
inline constexpr int kWinogradInput = 4;
inline constexpr int kWinogradPoints = kWinogradInput * kWinogradInput;
// The smallest image side a 3x3 convolution runs in Winograd form at. At 7 px the 2x2 tiles
// cover 8 x 8 (31% of the products are dropped) over only 16 GEMM rows, and the 16/9 larger
// filters (RN50's last stage: 16 MB a convolution) stream from memory faster than the GEMMs use
// them: the direct indirect GEMM is faster there.
inline constexpr int kWinogradMinSide = 14;

// A 3x3 stride-1 padding-1 convolution in Winograd's minimal filtering form F(2x2, 3x3) (Lavin &
// Gray, "Fast Algorithms for Convolutional Neural Networks", 2016): Y = A^T [U . V] A with
// U = G g G^T the transformed filter and V = B^T d B the transformed 4x4 input patch. Over the
// channels the element-wise product becomes 16 GEMMs (one per point of the 4x4 transform
// domain), each of tiles x in by in x out: 16 multiply-adds per 2x2 outputs and channel pair
// where the direct convolution needs 36 (2.25x fewer). The transforms are additions only
// (G's halves are applied once, at load). Its weights are 16/9 of the direct ones.
struct WinogradConv {
  std::array<PackedMatrix, kWinogradPoints> points;  // U at each point: out x in, packed.
  Eigen::RowVectorXf bias;
  WinogradKernel kernel;  // The transforms of the points' SIMD level.
};

// The transforms of 'level' (not kAuto); the caller checked simd_level_supported(level).
WinogradKernel winograd_kernel(SimdLevel level);

// The transformed filters of 'weight' (out x (ky, kx, in), a 3x3 kernel), packed for 'simd'.
WinogradConv winograd_conv(const RowMatrix& weight, Eigen::RowVectorXf bias, int in,
                           SimdLevel simd);

// 'conv' over the channels-last 'height' x 'width' image 'x' (zero padding 1), then max(., 0) if
// 'relu'. Returns the height*width x out channels-last output.
RowMatrix apply_winograd(const WinogradConv& conv, const RowMatrix& x, int height, int width,
                         ClipThreadPool& pool, bool relu);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_WINOGRAD_H_
