#include "core/perception/clip/clip_winograd.h"

#include <algorithm>
#include <cassert>
#include <utility>
#include <vector>

namespace vlpg {
namespace {

constexpr int kTaps = 3;  // The filter side F(2x2, 3x3) is for.
// A chunk's transformed inputs and products: three quarters of a Zen 4/5 core's 1 MB L2.
constexpr std::size_t kChunkBytes = std::size_t{768} << 10;
constexpr int kMinChunkTiles = 96;  // 8 AVX-512 row tiles.

// The input patch of tile (ty, tx): pointers to its 4x4 pixels (row-major), or to 'zeros' where
// the patch reaches into the padding.
std::array<const float*, kWinogradPoints> patch(const RowMatrix& x, int height, int width, int ty,
                                                int tx, const float* zeros) {
  std::array<const float*, kWinogradPoints> pixels{};
  for (int i = 0; i < kWinogradInput; ++i) {
    const int iy = ty * kWinogradOutput - 1 + i;
    for (int j = 0; j < kWinogradInput; ++j) {
      const int ix = tx * kWinogradOutput - 1 + j;
      const bool inside = iy >= 0 && iy < height && ix >= 0 && ix < width;
      pixels[i * kWinogradInput + j] = inside ? x.row(iy * width + ix).data() : zeros;
    }
  }
  return pixels;
}

// Tiles per chunk for 'in' -> 'out' channels: the chunk's transformed inputs and GEMM outputs
// (16 points each) stay in L2 between the transforms and the GEMMs, but a chunk keeps enough
// rows for full GEMM tiles and for its share of each weight read.
int chunk_tiles(int in, int out) {
  const int fit = static_cast<int>(kChunkBytes / (sizeof(float) * kWinogradPoints * (in + out)));
  return std::max(kMinChunkTiles, fit);
}

}  // namespace

WinogradConv winograd_conv(const RowMatrix& weight, Eigen::RowVectorXf bias, int in,
                           SimdLevel simd) {
  assert(weight.cols() == kTaps * kTaps * in);
  const auto out = static_cast<int>(weight.rows());
  // U = G g G^T with G = [1 0 0; 1/2 1/2 1/2; 1/2 -1/2 1/2; 0 0 1], for each (out, in) pair.
  std::array<RowMatrix, kWinogradPoints> u;
  for (RowMatrix& point : u) point.resize(out, in);
  for (int o = 0; o < out; ++o) {
    for (int c = 0; c < in; ++c) {
      const auto g = [&](int ky, int kx) { return weight(o, (ky * kTaps + kx) * in + c); };
      float gg[kWinogradInput][kTaps];  // G g.
      for (int kx = 0; kx < kTaps; ++kx) {
        gg[0][kx] = g(0, kx);
        gg[1][kx] = 0.5f * (g(0, kx) + g(1, kx) + g(2, kx));
        gg[2][kx] = 0.5f * (g(0, kx) - g(1, kx) + g(2, kx));
        gg[3][kx] = g(2, kx);
      }
      for (int a = 0; a < kWinogradInput; ++a) {
        u[a * 4 + 0](o, c) = gg[a][0];
        u[a * 4 + 1](o, c) = 0.5f * (gg[a][0] + gg[a][1] + gg[a][2]);
        u[a * 4 + 2](o, c) = 0.5f * (gg[a][0] - gg[a][1] + gg[a][2]);
        u[a * 4 + 3](o, c) = gg[a][2];
      }
    }
  }
  WinogradConv conv;
  conv.kernel = winograd_kernel(simd);
  for (int k = 0; k < kWinogradPoints; ++k) {
    conv.points[k] = PackedMatrix(u[k], simd);
    u[k] = RowMatrix();  // The unpacked copies live only while this convolution loads.
  }
  conv.bias = std::move(bias);
  return conv;
}

WinogradKernel winograd_kernel(SimdLevel level) {
  switch (level) {
    case SimdLevel::kAvx512:
      return simd_internal::avx512_winograd_kernel();
    case SimdLevel::kAvx2:
      return simd_internal::avx2_winograd_kernel();
    case SimdLevel::kScalar:
    case SimdLevel::kAuto:
      break;
  }
  return simd_internal::scalar_winograd_kernel();
}

RowMatrix apply_winograd(const WinogradConv& conv, const RowMatrix& x, int height, int width,
                         ClipThreadPool& pool, bool relu) {
  const int in = conv.points[0].in();
  const int out = conv.points[0].out();
  assert(x.rows() == height * width && x.cols() == in);
  const int tiles_x = (width + kWinogradOutput - 1) / kWinogradOutput;
  const int tiles = (height + kWinogradOutput - 1) / kWinogradOutput * tiles_x;
  // Chunks of tiles, a multiple of the threads when there are enough to go round.
  int chunks = (tiles + chunk_tiles(in, out) - 1) / chunk_tiles(in, out);
  if (chunks >= pool.size()) chunks = (chunks + pool.size() - 1) / pool.size() * pool.size();
  const int chunk = (tiles + chunks - 1) / chunks;
  const std::vector<float> zeros(static_cast<std::size_t>(in), 0.0f);
  RowMatrix y(height * width, out);
  // A chunk's three steps, each over a part so that threads can share a chunk: the input
  // transform of its tiles [a, b), the GEMMs of points [a, b), the output transform of tiles
  // [a, b). Point k of a chunk of n tiles from tile t0 on is rows [k * n, (k + 1) * n) of 'v'
  // and 'm'.
  const auto transform_input = [&](RowMatrix& v, int t0, int n, int a, int b) {
    std::array<float*, kWinogradPoints> to{};
    for (int t = t0 + a; t < t0 + b; ++t) {
      const auto from = patch(x, height, width, t / tiles_x, t % tiles_x, zeros.data());
      for (int k = 0; k < kWinogradPoints; ++k) to[k] = v.row(k * n + t - t0).data();
      conv.kernel.input(from.data(), in, to.data());
    }
  };
  const auto multiply = [&](const RowMatrix& v, RowMatrix& m, int n, int a, int b) {
    for (int k = a; k < b; ++k) {
      const GemmInput input{v.row(k * n).data(), static_cast<std::size_t>(in), n, in, 0};
      conv.points[k].multiply(input, 0, out, m.row(k * n).data(), static_cast<std::size_t>(out));
    }
  };
  const auto transform_output = [&](const RowMatrix& m, int t0, int n, int a, int b) {
    std::array<const float*, kWinogradPoints> from{};
    std::array<float*, kWinogradOutput * kWinogradOutput> pixels{};
    for (int t = t0 + a; t < t0 + b; ++t) {
      for (int k = 0; k < kWinogradPoints; ++k) from[k] = m.row(k * n + t - t0).data();
      for (int i = 0; i < kWinogradOutput; ++i) {
        for (int j = 0; j < kWinogradOutput; ++j) {
          const int py = t / tiles_x * kWinogradOutput + i;
          const int px = t % tiles_x * kWinogradOutput + j;
          pixels[i * kWinogradOutput + j] =
              py < height && px < width ? y.row(py * width + px).data() : nullptr;
        }
      }
      conv.kernel.output(from.data(), conv.bias.data(), out, relu, pixels.data());
    }
  };
  const auto rows = [&](int n) { return static_cast<Eigen::Index>(kWinogradPoints) * n; };
  if (chunks >= pool.size()) {
    // Whole chunks per thread.
    parallel_for(pool, chunks, [&](int first, int last) {
      RowMatrix v(rows(chunk), in), m(rows(chunk), out);
      for (int c = first; c < last; ++c) {
        const int n = std::min(chunk, tiles - c * chunk);
        transform_input(v, c * chunk, n, 0, n);
        multiply(v, m, n, 0, kWinogradPoints);
        transform_output(m, c * chunk, n, 0, n);
      }
    });
  } else {
    // Fewer chunks than threads (a 14 px image is one): the threads share each chunk, its tiles
    // and its 16 GEMMs (whole GEMMs per thread: three hand-offs a chunk, not one per GEMM).
    RowMatrix v(rows(chunk), in), m(rows(chunk), out);
    for (int c = 0; c < chunks; ++c) {
      const int t0 = c * chunk;
      const int n = std::min(chunk, tiles - t0);
      parallel_for(pool, n, [&](int a, int b) { transform_input(v, t0, n, a, b); });
      parallel_for(pool, kWinogradPoints, [&](int a, int b) { multiply(v, m, n, a, b); });
      parallel_for(pool, n, [&](int a, int b) { transform_output(m, t0, n, a, b); });
    }
  }
  return y;
}

}  // namespace vlpg
