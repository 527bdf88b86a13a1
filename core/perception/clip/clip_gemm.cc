#include "core/perception/clip/clip_gemm.h"

#include <sys/mman.h>

#include <algorithm>
#include <cassert>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

#include "core/perception/clip/clip_activation.h"

namespace vlpg {
namespace {

// Input channels per pass over a panel: 256 x 32 floats = 32 KB, which stays in L1 while every
// row block of the activations runs over it.
constexpr int kDepthBlock = 256;
// Activation rows per outer block: their kDepthBlock slice (384 KB) stays in L2 while all panels
// pass; a ViT frame (50 tokens), 7 frames at once or a prompt are one block: one weight read.
constexpr int kRowBlockRows = 384;
// Buffers from this size on start on a 2 MiB boundary and ask for transparent huge pages.
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
constexpr std::size_t kCacheLineBytes = 64;

// 'count' floats, zeroed, aligned for the kernels' loads (and to huge pages when large).
std::shared_ptr<float[]> allocate_zeroed(std::size_t count) {
  const std::size_t bytes = std::max<std::size_t>(count * sizeof(float), kCacheLineBytes);
  const std::size_t alignment = bytes >= kHugePageBytes ? kHugePageBytes : kCacheLineBytes;
  void* memory = std::aligned_alloc(alignment, (bytes + alignment - 1) / alignment * alignment);
  if (memory == nullptr) throw std::bad_alloc();
  // Only whole 2 MiB ranges become huge pages, so rounding the size up wastes nothing resident.
  if (alignment == kHugePageBytes)
    ::madvise(memory, bytes / kHugePageBytes * kHugePageBytes, MADV_HUGEPAGE);
  std::memset(memory, 0, bytes);
  return std::shared_ptr<float[]>(static_cast<float*>(memory), [](float* p) { std::free(p); });
}

// The first row of tile 'i' of 'tiles' over rows [r0, r1): the tiles differ by at most one row,
// so a block never ends in a tile of one or two rows (too few independent FMA chains to keep the
// pipes busy: a one-row AVX-512 tile runs at about a quarter of a full one's rate).
int tile_start(int r0, int r1, int tiles, int i) { return r0 + (r1 - r0) * i / tiles; }

// The epilogue of an empty product (in() == 0) on columns [begin, end) of 'y'.
void finish_without_depth(const GemmEpilogue& epilogue, int rows, int begin, int end, float* y,
                          std::size_t y_stride) {
  for (int r = 0; r < rows; ++r) {
    for (int j = begin; j < end; ++j) {
      float& value = y[r * y_stride + j];
      value = (epilogue.accumulate ? value : 0.0f) +
              (epilogue.bias != nullptr ? epilogue.bias[j] : 0.0f);
      if (epilogue.activation == Activation::kRelu) value = std::max(value, 0.0f);
      if (epilogue.activation == Activation::kQuickGelu) value = quick_gelu(value);
    }
  }
}

}  // namespace

GemmKernel gemm_kernel(SimdLevel level) {
  switch (level) {
    case SimdLevel::kAvx512:
      return simd_internal::avx512_gemm_kernel();
    case SimdLevel::kAvx2:
      return simd_internal::avx2_gemm_kernel();
    case SimdLevel::kScalar:
    case SimdLevel::kAuto:
      break;
  }
  return simd_internal::scalar_gemm_kernel();
}

SimdLevel resolve_clip_simd_level(SimdLevel requested) {
  if (requested == SimdLevel::kAuto) {
    const char* forced = std::getenv("VLPG_SIMD");
    if (forced != nullptr && *forced != '\0') {
      const std::string name(forced);
      if (name == "scalar") {
        requested = SimdLevel::kScalar;
      } else if (name == "avx2") {
        requested = SimdLevel::kAvx2;
      } else if (name == "avx512") {
        requested = SimdLevel::kAvx512;
      } else {
        throw std::invalid_argument("VLPG_SIMD=" + name + ": expected scalar, avx2 or avx512");
      }
      if (!simd_level_supported(requested)) {
        throw std::invalid_argument("VLPG_SIMD=" + name + ": this CPU cannot execute " + name);
      }
    }
  }
  return resolve_simd_level(requested);
}

PackedMatrix::PackedMatrix(const StridedWeights& weight, SimdLevel level)
    : out_(static_cast<int>(weight.rows())),
      in_(static_cast<int>(weight.cols())),
      level_(level),
      kernel_(gemm_kernel(level)) {
  assert(level != SimdLevel::kAuto);
  const int panels = (out_ + kGemmPanelColumns - 1) / kGemmPanelColumns;
  std::shared_ptr<float[]> data =
      allocate_zeroed(static_cast<std::size_t>(panels) * in_ * kGemmPanelColumns);
  for (int o = 0; o < out_; ++o) {
    float* dst = data.get() + static_cast<size_t>(o / kGemmPanelColumns) * in_ * kGemmPanelColumns +
                 o % kGemmPanelColumns;
    for (int k = 0; k < in_; ++k) dst[static_cast<size_t>(k) * kGemmPanelColumns] = weight(o, k);
  }
  data_ = std::move(data);
}

RowMatrix PackedMatrix::unpacked() const {
  RowMatrix weight(out_, in_);
  for (int o = 0; o < out_; ++o) {
    const float* src = panel(o / kGemmPanelColumns) + o % kGemmPanelColumns;
    for (int k = 0; k < in_; ++k) weight(o, k) = src[static_cast<size_t>(k) * kGemmPanelColumns];
  }
  return weight;
}

GemmInput GemmInput::of(const RowMatrix& x) {
  return GemmInput{x.data(), static_cast<std::size_t>(x.cols()), static_cast<int>(x.rows()),
                   static_cast<int>(x.cols()), 0};
}

void PackedMatrix::multiply(const RowMatrix& x, int begin, int end, RowMatrix& y) const {
  assert(x.cols() == in_ && y.cols() == out_ && y.rows() == x.rows());
  multiply(GemmInput::of(x), begin, end, y.data(), static_cast<std::size_t>(y.cols()));
}

void PackedMatrix::multiply(const GemmInput& x, int begin, int end, float* y, std::size_t y_stride,
                            const GemmEpilogue& epilogue) const {
  assert(0 <= begin && begin <= end && end <= out_);
  assert(x.segment_depth > 0 ? in_ % x.segment_depth == 0 : in_ == 0);
  const int rows = x.rows;
  const int tile_rows = kernel_.max_rows;
  const int row_block = std::max(1, kRowBlockRows / tile_rows) * tile_rows;
  const int first_panel = begin / kGemmPanelColumns;
  const int last_panel = (end + kGemmPanelColumns - 1) / kGemmPanelColumns;
  if (in_ == 0) {
    finish_without_depth(epilogue, rows, begin, end, y, y_stride);
    return;
  }
  // Depth blocks never straddle a segment, and a segment is cut into equal blocks (288 channels
  // run as 2 x 144, not 256 + 32: a short block pays the tile's load and store for little work).
  const int segment = x.segment_depth;
  const int blocks_per_segment = (segment + kDepthBlock - 1) / kDepthBlock;
  const int block = (segment + blocks_per_segment - 1) / blocks_per_segment;
  // Per row block, each panel runs whole (all depth blocks) before the next: its weights stream
  // sequentially, and a depth block of it stays in L1 while every row tile passes over it.
  for (int r0 = 0; r0 < rows; r0 += row_block) {
    const int r1 = std::min(rows, r0 + row_block);
    const int tiles = (r1 - r0 + tile_rows - 1) / tile_rows;
    for (int p = first_panel; p < last_panel; ++p) {
      const int column = p * kGemmPanelColumns;
      const int first = std::max(begin, column) - column;
      const int count = std::min(end, column + kGemmPanelColumns) - column - first;
      const float* bias = epilogue.bias != nullptr ? epilogue.bias + column : nullptr;
      for (int k0 = 0; k0 < in_;) {
        const int offset = k0 % segment;
        const int depth = std::min(block, segment - offset);
        const float* a =
            x.data + static_cast<std::size_t>(k0 / segment) * x.segment_stride + offset;
        const bool last = k0 + depth == in_;
        for (int i = 0; i < tiles; ++i) {
          const int r = tile_start(r0, r1, tiles, i);
          kernel_.tile(GemmTile{a + r * x.row_stride, x.row_stride,
                                panel(p) + static_cast<size_t>(k0) * kGemmPanelColumns, depth,
                                tile_start(r0, r1, tiles, i + 1) - r, y + r * y_stride + column,
                                y_stride, first, count, k0 > 0 || epilogue.accumulate,
                                last ? bias : nullptr,
                                last ? epilogue.activation : Activation::kNone});
        }
        k0 += depth;
      }
    }
  }
}

void PackedMatrix::multiply(const IndirectInput& x, int begin, int end, float* y,
                            std::size_t y_stride, const GemmEpilogue& epilogue) const {
  assert(0 <= begin && begin <= end && end <= out_);
  assert(x.taps * x.channels == in_ && in_ > 0);
  const int tile_rows = kernel_.max_rows;
  const int row_block = std::max(1, kRowBlockRows / tile_rows) * tile_rows;
  // A block is 'block_taps' whole taps, or one tap's channels cut into equal slices.
  const int slices = (x.channels + kDepthBlock - 1) / kDepthBlock;
  const int slice = (x.channels + slices - 1) / slices;
  const int most_taps = std::max(1, kDepthBlock / x.channels);  // Per block.
  const int tap_blocks = (x.taps + most_taps - 1) / most_taps;
  // 9 taps of 64 channels run as 3 x 3 taps, not 4 + 4 + 1 (as segments are split evenly).
  const int block_taps = slices > 1 ? 1 : (x.taps + tap_blocks - 1) / tap_blocks;
  for (int r0 = 0; r0 < x.row_count; r0 += row_block) {
    const int r1 = std::min(x.row_count, r0 + row_block);
    const int tiles = (r1 - r0 + tile_rows - 1) / tile_rows;
    for (int p = begin / kGemmPanelColumns; p * kGemmPanelColumns < end; ++p) {
      const int column = p * kGemmPanelColumns;
      const int first = std::max(begin, column) - column;
      const int count = std::min(end, column + kGemmPanelColumns) - column - first;
      const float* bias = epilogue.bias != nullptr ? epilogue.bias + column : nullptr;
      for (int t0 = 0; t0 < x.taps; t0 += block_taps) {
        const int taps = std::min(block_taps, x.taps - t0);
        for (int c0 = 0; c0 < x.channels; c0 += slice) {
          const int depth = std::min(slice, x.channels - c0);
          const int k0 = t0 * x.channels + c0;
          const bool last = k0 + taps * depth == in_;
          for (int i = 0; i < tiles; ++i) {
            const int r = tile_start(r0, r1, tiles, i);
            GemmTile tile{nullptr,
                          0,
                          panel(p) + static_cast<size_t>(k0) * kGemmPanelColumns,
                          depth,
                          tile_start(r0, r1, tiles, i + 1) - r,
                          y + r * y_stride + column,
                          y_stride,
                          first,
                          count,
                          k0 > 0 || epilogue.accumulate,
                          last ? bias : nullptr,
                          last ? epilogue.activation : Activation::kNone};
            tile.indirection = x.rows + static_cast<std::size_t>(r) * x.taps + t0;
            tile.indirection_stride = static_cast<std::size_t>(x.taps);
            tile.taps = taps;
            tile.channel = c0;
            kernel_.tile(tile);
          }
        }
      }
    }
  }
}

}  // namespace vlpg
