#include "core/perception/clip/pil_bicubic_resize.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vlpg {
namespace {

constexpr double kCubicA = -0.5;            // Pillow's bicubic_filter
constexpr double kCubicSupport = 2.0;       // Kernel half-width at scale 1, input pixels.
constexpr int kPrecisionBits = 32 - 8 - 2;  // Pillow's PRECISION_BITS for 8-bit images.

// One output pixel's taps: input pixels first .. first + weights.size() - 1.
struct Taps {
  int first = 0;
  std::vector<std::int32_t> weights;  // Fixed point, kPrecisionBits fraction bits.
};

std::int32_t to_fixed_point(double weight) {
  const double scaled = weight * (1 << kPrecisionBits);
  return static_cast<std::int32_t>(weight < 0 ? scaled - 0.5 : scaled + 0.5);
}

// Pillow's precompute_coeffs + normalize_coeffs_8bpc for 'in_size' -> 'out_size' pixels.
std::vector<Taps> compute_taps(int in_size, int out_size) {
  const double scale = static_cast<double>(in_size) / out_size;
  const double filter_scale = std::max(scale, 1.0);
  const double support = kCubicSupport * filter_scale;
  const double inverse_filter_scale = 1.0 / filter_scale;  // Multiplied, as Pillow does.
  std::vector<Taps> taps(static_cast<std::size_t>(out_size));
  for (int xx = 0; xx < out_size; ++xx) {
    const double center = (xx + 0.5) * scale;
    // Pillow rounds the tap range as (int)(v + 0.5), truncating toward zero.
    const int first = std::max(static_cast<int>(std::trunc(center - support + 0.5)), 0);
    const int end = std::min(static_cast<int>(std::trunc(center + support + 0.5)), in_size);
    std::vector<double> weights;
    double total = 0.0;
    for (int x = first; x < end; ++x) {
      weights.push_back(pil_bicubic_kernel((x - center + 0.5) * inverse_filter_scale));
      total += weights.back();
    }
    Taps& t = taps[static_cast<std::size_t>(xx)];
    t.first = first;
    for (const double w : weights)
      t.weights.push_back(to_fixed_point(total != 0.0 ? w / total : w));
  }
  return taps;
}

std::uint8_t clip8(std::int64_t accumulator) {
  if (accumulator <= 0) return 0;
  if (accumulator >= (std::int64_t{255} + 1) << kPrecisionBits) return 255;
  return static_cast<std::uint8_t>(accumulator >> kPrecisionBits);
}

// Pillow's ImagingResampleHorizontal_8bpc: 'src' (CV_8UC(n)) to 'out_width' columns.
cv::Mat resample_horizontal(const cv::Mat& src, int out_width) {
  const int channels = src.channels();
  const std::vector<Taps> taps = compute_taps(src.cols, out_width);
  cv::Mat out(src.rows, out_width, src.type());
  std::vector<std::int64_t> sums(static_cast<std::size_t>(channels));
  for (int y = 0; y < src.rows; ++y) {
    const std::uint8_t* in = src.ptr<std::uint8_t>(y);
    std::uint8_t* out_pixel = out.ptr<std::uint8_t>(y);
    for (const Taps& t : taps) {
      std::fill(sums.begin(), sums.end(), std::int64_t{1} << (kPrecisionBits - 1));  // Rounds.
      const std::uint8_t* tap = in + static_cast<std::ptrdiff_t>(t.first) * channels;
      for (const std::int32_t weight : t.weights) {
        for (int c = 0; c < channels; ++c) sums[c] += std::int64_t{tap[c]} * weight;
        tap += channels;
      }
      for (int c = 0; c < channels; ++c) *out_pixel++ = clip8(sums[c]);
    }
  }
  return out;
}

// Pillow's ImagingResampleVertical_8bpc: 'src' (CV_8UC(n)) to 'out_height' rows.
cv::Mat resample_vertical(const cv::Mat& src, int out_height) {
  const std::vector<Taps> taps = compute_taps(src.rows, out_height);
  cv::Mat out(out_height, src.cols, src.type());
  const auto row_length =
      static_cast<std::size_t>(src.cols) * static_cast<std::size_t>(src.channels());
  std::vector<std::int64_t> sums(row_length);
  for (int yy = 0; yy < out_height; ++yy) {
    const Taps& t = taps[static_cast<std::size_t>(yy)];
    std::fill(sums.begin(), sums.end(), std::int64_t{1} << (kPrecisionBits - 1));  // Rounds.
    for (std::size_t k = 0; k < t.weights.size(); ++k) {
      const std::uint8_t* in = src.ptr<std::uint8_t>(t.first + static_cast<int>(k));
      for (std::size_t j = 0; j < row_length; ++j) sums[j] += std::int64_t{in[j]} * t.weights[k];
    }
    std::uint8_t* out_row = out.ptr<std::uint8_t>(yy);
    for (std::size_t j = 0; j < row_length; ++j) out_row[j] = clip8(sums[j]);
  }
  return out;
}

}  // namespace

double pil_bicubic_kernel(double x) {
  x = std::abs(x);
  if (x < 1.0) return ((kCubicA + 2.0) * x - (kCubicA + 3.0)) * x * x + 1.0;
  if (x < 2.0) return (((x - 5.0) * x + 8.0) * x - 4.0) * kCubicA;
  return 0.0;
}

cv::Mat pil_bicubic_resize(const cv::Mat& src, cv::Size size) {
  if (src.empty()) throw std::invalid_argument("pil_bicubic_resize: empty image");
  if (src.depth() != CV_8U) {
    throw std::invalid_argument("pil_bicubic_resize: image depth must be CV_8U, got depth " +
                                std::to_string(src.depth()));
  }
  if (size.width < 1 || size.height < 1) {
    throw std::invalid_argument("pil_bicubic_resize: output size must be positive, got " +
                                std::to_string(size.width) + "x" + std::to_string(size.height));
  }
  cv::Mat out = src;
  if (size.width != out.cols) out = resample_horizontal(out, size.width);
  if (size.height != out.rows) out = resample_vertical(out, size.height);
  return out.data == src.data ? src.clone() : out;
}

}  // namespace vlpg
