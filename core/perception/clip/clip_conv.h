#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_CONV_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_CONV_H_

#include <memory>
#include <string>

#include "core/perception/clip/clip_ops.h"
#include "core/perception/clip/clip_winograd.h"
#include "core/perception/clip/safetensors.h"

namespace vlpg {

// A feature map, channels last: one row per pixel (row-major over height x width).
struct FeatureMap {
  int height = 0;
  int width = 0;
  RowMatrix pixels;  // height*width x channels.
};

// A square 2-D convolution with its eval-mode BatchNorm folded in: a GEMM (1x1), an indirect
// GEMM over the taps (k x k, any stride), or for a 3x3 stride-1 padding-1 convolution loaded
// with 'winograd' Winograd's F(2x2, 3x3) (then 'linear' is empty: the weights live in
// 'winograd' only).
struct Conv2d {
  Linear linear;  // out x kernel*kernel*in, columns ordered (ky, kx, in).
  int in = 0;
  int kernel = 1;
  int stride = 1;
  int padding = 0;
  std::shared_ptr<const WinogradConv> winograd;  // Set: runs as apply_winograd.
};

// Loads the bias-free conv "<conv>.weight" (out x in x k x k) and folds the BatchNorm
// "<bn>.{weight,bias,running_mean,running_var}" (eps 1e-5) into it.
// The folded weights are packed for the kernels of 'simd', as Winograd filters if 'winograd'
// (only for kernel 3, stride 1, padding 1: std::invalid_argument otherwise).
Conv2d load_conv_bn(const TensorMap& weights, const std::string& conv, const std::string& bn,
                    int in, int out, int kernel, int stride, int padding, SimdLevel simd,
                    bool winograd = false);
// The convolution of the folded 'weight' (out x (ky, kx, in)) and 'bias', packed for 'simd' as
// load_conv_bn packs it.
Conv2d make_conv(const RowMatrix& weight, Eigen::RowVectorXf bias, int in, int kernel, int stride,
                 int padding, SimdLevel simd, bool winograd = false);

// 'conv' applied to 'x', then max(., 0) if 'relu' (in the GEMM's epilogue: no extra pass).
FeatureMap apply(const Conv2d& conv, const FeatureMap& x, ClipThreadPool& pool, bool relu = false);
// max(residual + conv(x), 0) for a 1x1 stride-1 'conv': a Bottleneck's last convolution, its
// shortcut and ReLU in one pass over the output ('residual' becomes the output).
FeatureMap apply_residual_relu(const Conv2d& conv, const FeatureMap& x, FeatureMap residual,
                               ClipThreadPool& pool);
// nn.AvgPool2d('size') (stride 'size', no padding, floor).
FeatureMap average_pool(const FeatureMap& x, int size);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_CONV_H_
