#ifndef VLPG_CORE_PERCEPTION_IMAGE_DECODE_H_
#define VLPG_CORE_PERCEPTION_IMAGE_DECODE_H_

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace vlpg {

// The size a JPEG or PNG file declares in its header, read without decoding any pixel.
struct ImageHeader {
  enum class Format { kJpeg, kPng };
  Format format = Format::kJpeg;
  int width = 0;   // Pixels, >= 1.
  int height = 0;  // Pixels, >= 1.
};

// Reads the header of 'bytes': a JPEG's first start-of-frame segment or a PNG's IHDR chunk.
// nullopt when 'bytes' is neither, or the header is cut short or declares a zero side.
std::optional<ImageHeader> read_image_header(std::span<const unsigned char> bytes);

// Limits on an image from outside (a robot's camera frame, a posted node's JPEG), checked on the
// header before the decoder allocates: OpenCV alone accepts up to 2^30 pixels, so a 652-byte
// file declaring 30000 x 30000 would make it allocate 2.7 GB.
struct ImageDecodeOptions {
  int max_side_px = 8192;                // Largest width or height, pixels, >= 1.
  std::int64_t max_pixels = 16'777'216;  // Largest width x height (16 MP), >= 1.
};

// A refused image; the message says why (not a JPEG or PNG, too large with its size, corrupt).
class ImageDecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Decodes a JPEG or PNG 'bytes' to 8-bit BGR after checking its header against 'options'.
// Throws ImageDecodeError for anything else (other formats, sizes over the limits, bad data).
cv::Mat decode_image(std::span<const unsigned char> bytes, const ImageDecodeOptions& options = {});

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_IMAGE_DECODE_H_
