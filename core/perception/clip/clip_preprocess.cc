#include "core/perception/clip/clip_preprocess.h"

#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/perception/clip/pil_bicubic_resize.h"

namespace vlpg {
namespace {

// torchvision's Resize(resolution) of a 'size' image: the shorter side becomes 'resolution', the
// longer int(resolution * long / short), truncated.
cv::Size resized_size(cv::Size size, int resolution) {
  const bool portrait = size.width <= size.height;
  const int shorter = portrait ? size.width : size.height;
  const int longer = portrait ? size.height : size.width;
  const auto scaled =
      static_cast<int>(static_cast<double>(std::int64_t{resolution} * longer) / shorter);
  return portrait ? cv::Size(resolution, scaled) : cv::Size(scaled, resolution);
}

// torchvision's CenterCrop offset: int(round(excess / 2.0)), Python rounding halves to even.
int centre_crop_offset(int excess) {
  const int half = excess / 2;
  return (excess % 2 == 1 && half % 2 == 1) ? half + 1 : half;
}

void check_input(const cv::Mat& image, int resolution) {
  if (image.empty()) throw std::invalid_argument("clip_preprocess: empty image");
  if (image.depth() != CV_8U) {
    throw std::invalid_argument("clip_preprocess: image must be 8-bit (CV_8U), got OpenCV depth " +
                                std::to_string(image.depth()));
  }
  if (image.channels() != 1 && image.channels() != 3) {
    throw std::invalid_argument(
        "clip_preprocess: image must have 1 (gray) or 3 (BGR) channels, got " +
        std::to_string(image.channels()));
  }
  if (resolution < 1) {
    throw std::invalid_argument("clip_preprocess: resolution must be >= 1, got " +
                                std::to_string(resolution));
  }
}

}  // namespace

ClipImage clip_preprocess(const cv::Mat& bgr, int resolution) {
  check_input(bgr, resolution);
  const cv::Mat resized = pil_bicubic_resize(bgr, resized_size(bgr.size(), resolution));
  const cv::Rect window(centre_crop_offset(resized.cols - resolution),
                        centre_crop_offset(resized.rows - resolution), resolution, resolution);
  const cv::Mat crop = resized(window);
  ClipImage image{resolution, std::vector<float>(3 * std::size_t(resolution) * resolution)};
  const int channels = crop.channels();
  const std::size_t plane = std::size_t(resolution) * resolution;
  for (int y = 0; y < resolution; ++y) {
    const auto* row = crop.ptr<std::uint8_t>(y);
    for (int x = 0; x < resolution; ++x) {
      for (int rgb = 0; rgb < 3; ++rgb) {
        const int source_channel = channels == 1 ? 0 : 2 - rgb;  // BGR -> RGB.
        // ToTensor then Normalize, both in float32 as torchvision computes them.
        const float unit = static_cast<float>(row[x * channels + source_channel]) / 255.0f;
        image.chw[rgb * plane + std::size_t(y) * resolution + x] =
            (unit - kClipMeanRgb[rgb]) / kClipStdRgb[rgb];
      }
    }
  }
  return image;
}

}  // namespace vlpg
