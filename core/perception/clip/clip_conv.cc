#include "core/perception/clip/clip_conv.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace vlpg {
namespace {

constexpr float kBatchNormEpsilon = 1e-5f;  // nn.BatchNorm2d's default, as CLIP uses it.

// The indirection rows of 'conv' over 'x': for each output pixel, one pointer per tap (ky, kx)
// to the input pixel it reads, or to 'zeros' where the tap falls in the padding. Nine pointers a
// pixel replace a 9 x channels im2col row, and unlike a GEMM over the zero-padded image no
// padding pixels are computed and dropped (that cost 14% at 14 px and 29% at 7 px).
std::vector<const float*> indirection(const Conv2d& conv, const FeatureMap& x, int out_height,
                                      int out_width, const float* zeros) {
  const int taps = conv.kernel * conv.kernel;
  std::vector<const float*> rows(static_cast<std::size_t>(out_height) * out_width * taps);
  const float** row = rows.data();
  for (int oy = 0; oy < out_height; ++oy) {
    for (int ox = 0; ox < out_width; ++ox) {
      for (int ky = 0; ky < conv.kernel; ++ky) {
        const int iy = oy * conv.stride - conv.padding + ky;
        for (int kx = 0; kx < conv.kernel; ++kx) {
          const int ix = ox * conv.stride - conv.padding + kx;
          const bool inside = iy >= 0 && iy < x.height && ix >= 0 && ix < x.width;
          *row++ = inside ? x.pixels.row(iy * x.width + ix).data() : zeros;
        }
      }
    }
  }
  return rows;
}

// A k x k convolution as an indirect GEMM: the tiles read each tap through its pointer.
RowMatrix apply_indirect(const Conv2d& conv, const FeatureMap& x, int out_height, int out_width,
                         ClipThreadPool& pool, Activation activation) {
  const std::vector<float> zeros(static_cast<std::size_t>(conv.in), 0.0f);
  const std::vector<const float*> rows = indirection(conv, x, out_height, out_width, zeros.data());
  const IndirectInput input{rows.data(), out_height * out_width, conv.kernel * conv.kernel,
                            conv.in};
  const PackedMatrix& weight = conv.linear.weight;
  const int out = weight.out();
  RowMatrix y(input.row_count, out);
  const GemmEpilogue epilogue = epilogue_of(conv.linear, activation);
  parallel_panels(pool, out, [&](int begin, int end) {
    weight.multiply(input, begin, end, y.data(), static_cast<std::size_t>(out), epilogue);
  });
  return y;
}

}  // namespace

Conv2d load_conv_bn(const TensorMap& weights, const std::string& conv, const std::string& bn,
                    int in, int out, int kernel, int stride, int padding, SimdLevel simd,
                    bool winograd) {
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
  return make_conv(folded, std::move(bias), in, kernel, stride, padding, simd, winograd);
}

Conv2d make_conv(const RowMatrix& weight, Eigen::RowVectorXf bias, int in, int kernel, int stride,
                 int padding, SimdLevel simd, bool winograd) {
  if (!winograd) {
    return Conv2d{{PackedMatrix(weight, simd), std::move(bias)}, in, kernel, stride, padding, {}};
  }
  if (kernel != 3 || stride != 1 || padding != 1) {
    throw std::invalid_argument("winograd: needs kernel 3, stride 1, padding 1, not kernel " +
                                std::to_string(kernel) + ", stride " + std::to_string(stride) +
                                ", padding " + std::to_string(padding));
  }
  return Conv2d{
      {},
      in,
      kernel,
      stride,
      padding,
      std::make_shared<const WinogradConv>(winograd_conv(weight, std::move(bias), in, simd))};
}

FeatureMap apply(const Conv2d& conv, const FeatureMap& x, ClipThreadPool& pool, bool relu) {
  const Activation activation = relu ? Activation::kRelu : Activation::kNone;
  FeatureMap y;
  y.height = (x.height + 2 * conv.padding - conv.kernel) / conv.stride + 1;
  y.width = (x.width + 2 * conv.padding - conv.kernel) / conv.stride + 1;
  if (conv.winograd) {
    y.pixels = apply_winograd(*conv.winograd, x.pixels, x.height, x.width, pool, relu);
  } else if (conv.kernel == 1 && conv.stride == 1 && conv.padding == 0) {
    y.pixels = apply(conv.linear, x.pixels, pool, activation);
  } else {
    y.pixels = apply_indirect(conv, x, y.height, y.width, pool, activation);
  }
  return y;
}

FeatureMap apply_residual_relu(const Conv2d& conv, const FeatureMap& x, FeatureMap residual,
                               ClipThreadPool& pool) {
  assert(conv.kernel == 1 && conv.stride == 1 && conv.padding == 0);
  assert(residual.height == x.height && residual.width == x.width);
  assert(residual.pixels.cols() == conv.linear.weight.out());
  GemmEpilogue epilogue = epilogue_of(conv.linear, Activation::kRelu);
  epilogue.accumulate = true;
  gemm(conv.linear.weight, GemmInput::of(x.pixels), epilogue, residual.pixels.data(),
       static_cast<std::size_t>(residual.pixels.cols()), pool);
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
