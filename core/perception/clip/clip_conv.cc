#include "core/perception/clip/clip_conv.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace vlpg {
namespace {

constexpr float kBatchNormEpsilon = 1e-5f;  // nn.BatchNorm2d's default, as CLIP uses it.
// Below this many input channels a kernel row's taps are too short a depth for the GEMM tiles
// (the stem's first convolution, 3 channels): those convolutions keep im2col.
constexpr int kMinShiftedChannels = 8;
// The shifted-row GEMM computes 2 * padding dropped pixels per image row. Measured on RN50's 3x3
// convolutions (AVX-512): faster than im2col from 28 pixels wide on (1.1x at 28, 1.4x at 56,
// 2x at 112), slower at 14 (0.92x) and 7 (0.85x). So it needs this many image columns per
// padding column.
constexpr int kMinShiftedWidthPerPadding = 16;

// One row per output pixel holding its kernel*kernel*in receptive field, zeros outside 'x'
// (written where they fall: zero-filling the whole matrix first cost a pass over it).
RowMatrix im2col(const Conv2d& conv, const FeatureMap& x, int out_height, int out_width) {
  const int taps = conv.kernel * conv.kernel;
  RowMatrix cols(out_height * out_width, taps * conv.in);
  for (int oy = 0; oy < out_height; ++oy) {
    for (int ox = 0; ox < out_width; ++ox) {
      float* row = cols.row(oy * out_width + ox).data();
      for (int ky = 0; ky < conv.kernel; ++ky) {
        const int iy = oy * conv.stride - conv.padding + ky;
        for (int kx = 0; kx < conv.kernel; ++kx) {
          const int ix = ox * conv.stride - conv.padding + kx;
          float* dst = row + (ky * conv.kernel + kx) * conv.in;
          if (iy < 0 || iy >= x.height || ix < 0 || ix >= x.width) {
            std::fill(dst, dst + conv.in, 0.0f);
          } else {
            const float* src = x.pixels.row(iy * x.width + ix).data();
            std::copy(src, src + conv.in, dst);
          }
        }
      }
    }
  }
  return cols;
}

// x with 'padding' zero pixels on every side, channels last, plus kernel - 1 zero pixels at the
// end: the last output rows of a shifted-row GEMM read that far past the padded image.
RowMatrix pad(const FeatureMap& x, int padding, int kernel) {
  const int width = x.width + 2 * padding;
  const int height = x.height + 2 * padding;
  const auto channels = static_cast<int>(x.pixels.cols());
  RowMatrix padded(height * width + kernel - 1, channels);
  float* out = padded.data();
  auto zeros = [&](int pixels) { out = std::fill_n(out, pixels * channels, 0.0f); };
  zeros(padding * width + padding);
  for (int y = 0; y < x.height; ++y) {
    out = std::copy_n(x.pixels.row(y * x.width).data(), x.width * channels, out);
    zeros(y + 1 < x.height ? 2 * padding : 0);
  }
  zeros(static_cast<int>(padded.data() + padded.size() - out) / channels);
  return padded;
}

// A stride-1 convolution without im2col: one GEMM row per pixel of the padded width (the
// 2 * padding rows past each image row are computed and dropped), reading each kernel row's taps
// straight from the padded input (GemmInput's segments).
FeatureMap apply_shifted(const Conv2d& conv, const FeatureMap& x, int out_height, int out_width,
                         int num_threads, bool relu) {
  const int padded_width = x.width + 2 * conv.padding;
  const RowMatrix padded = pad(x, conv.padding, conv.kernel);
  const GemmInput input{padded.data(), static_cast<std::size_t>(conv.in), out_height * padded_width,
                        conv.kernel * conv.in, static_cast<std::size_t>(padded_width) * conv.in};
  const int out = conv.linear.weight.out();
  RowMatrix wide(input.rows, out);
  gemm(conv.linear.weight, input,
       epilogue_of(conv.linear, relu ? Activation::kRelu : Activation::kNone), wide.data(),
       static_cast<std::size_t>(out), num_threads);
  FeatureMap y{out_height, out_width, RowMatrix(out_height * out_width, out)};
  for (int oy = 0; oy < out_height; ++oy) {
    y.pixels.middleRows(oy * out_width, out_width) = wide.middleRows(oy * padded_width, out_width);
  }
  return y;
}

}  // namespace

Conv2d load_conv_bn(const TensorMap& weights, const std::string& conv, const std::string& bn,
                    int in, int out, int kernel, int stride, int padding, SimdLevel simd) {
  const int taps = kernel * kernel;
  const RowMatrix raw = load_matrix(weights, conv + ".weight", out, in * taps);  // (in, ky, kx)
  const Eigen::RowVectorXf gamma = load_vector(weights, bn + ".weight", out);
  const Eigen::RowVectorXf beta = load_vector(weights, bn + ".bias", out);
  const Eigen::RowVectorXf mean = load_vector(weights, bn + ".running_mean", out);
  const Eigen::RowVectorXf var = load_vector(weights, bn + ".running_var", out);
  RowMatrix folded(out, taps * in);
  Eigen::RowVectorXf bias(out);
  for (int o = 0; o < out; ++o) {
    const float scale = gamma[o] / std::sqrt(var[o] + kBatchNormEpsilon);
    for (int c = 0; c < in; ++c) {
      for (int t = 0; t < taps; ++t) folded(o, t * in + c) = raw(o, c * taps + t);
    }
    folded.row(o) *= scale;
    bias[o] = beta[o] - mean[o] * scale;
  }
  return Conv2d{{PackedMatrix(folded, simd), std::move(bias)}, in, kernel, stride, padding};
}

FeatureMap apply(const Conv2d& conv, const FeatureMap& x, int num_threads, bool relu) {
  const Activation activation = relu ? Activation::kRelu : Activation::kNone;
  FeatureMap y;
  y.height = (x.height + 2 * conv.padding - conv.kernel) / conv.stride + 1;
  y.width = (x.width + 2 * conv.padding - conv.kernel) / conv.stride + 1;
  if (conv.kernel == 1 && conv.stride == 1 && conv.padding == 0) {
    y.pixels = apply(conv.linear, x.pixels, num_threads, activation);
  } else if (conv.stride == 1 && conv.in >= kMinShiftedChannels &&
             x.width >= kMinShiftedWidthPerPadding * conv.padding) {
    y = apply_shifted(conv, x, y.height, y.width, num_threads, relu);
  } else {
    y.pixels = apply(conv.linear, im2col(conv, x, y.height, y.width), num_threads, activation);
  }
  return y;
}

FeatureMap apply_residual_relu(const Conv2d& conv, const FeatureMap& x, FeatureMap residual,
                               int num_threads) {
  assert(conv.kernel == 1 && conv.stride == 1 && conv.padding == 0);
  assert(residual.height == x.height && residual.width == x.width);
  assert(residual.pixels.cols() == conv.linear.weight.out());
  GemmEpilogue epilogue = epilogue_of(conv.linear, Activation::kRelu);
  epilogue.accumulate = true;
  gemm(conv.linear.weight, GemmInput::of(x.pixels), epilogue, residual.pixels.data(),
       static_cast<std::size_t>(residual.pixels.cols()), num_threads);
  return residual;
}

FeatureMap average_pool(const FeatureMap& x, int size) {
  if (size == 1) return x;
  FeatureMap y{x.height / size, x.width / size, RowMatrix()};
  y.pixels = RowMatrix::Zero(y.height * y.width, x.pixels.cols());
  for (int oy = 0; oy < y.height; ++oy) {
    for (int ox = 0; ox < y.width; ++ox) {
      auto out = y.pixels.row(oy * y.width + ox);
      for (int dy = 0; dy < size; ++dy) {
        for (int dx = 0; dx < size; ++dx)
          out += x.pixels.row((oy * size + dy) * x.width + ox * size + dx);
      }
      out /= static_cast<float>(size * size);
    }
  }
  return y;
}

}  // namespace vlpg
