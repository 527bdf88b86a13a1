#include "core/perception/image_decode.h"

#include <algorithm>
#include <array>
#include <opencv2/imgcodecs.hpp>
#include <vector>

namespace vlpg {
namespace {

std::uint32_t read_be(std::span<const unsigned char> bytes, std::size_t at, std::size_t n) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v = (v << 8) | bytes[at + i];
  return v;
}

// JPEG start-of-frame markers: SOF0-3, SOF5-7, SOF9-11, SOF13-15 (ITU-T T.81 table B.1).
bool is_start_of_frame(unsigned char marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

// Markers that stand alone, with no length field: TEM, RST0-7, SOI, EOI.
bool is_standalone(unsigned char marker) {
  return marker == 0x01 || (marker >= 0xD0 && marker <= 0xD9);
}

std::optional<ImageHeader> jpeg_header(std::span<const unsigned char> bytes) {
  std::size_t at = 2;  // After SOI.
  while (at < bytes.size()) {
    if (bytes[at] != 0xFF) return std::nullopt;
    while (at < bytes.size() && bytes[at] == 0xFF) ++at;  // Fill bytes.
    if (at >= bytes.size()) return std::nullopt;
    const unsigned char marker = bytes[at++];
    if (is_standalone(marker)) continue;
    if (at + 2 > bytes.size()) return std::nullopt;
    const std::uint32_t length = read_be(bytes, at, 2);
    if (length < 2 || at + length > bytes.size()) return std::nullopt;
    if (is_start_of_frame(marker)) {
      if (length < 7) return std::nullopt;
      // Segment: length (2), sample precision (1), height (2), width (2).
      const auto height = static_cast<int>(read_be(bytes, at + 3, 2));
      const auto width = static_cast<int>(read_be(bytes, at + 5, 2));
      if (width == 0 || height == 0) return std::nullopt;  // A DNL-defined height: not supported.
      return ImageHeader{ImageHeader::Format::kJpeg, width, height};
    }
    if (marker == 0xDA) return std::nullopt;  // Scan data before any frame header.
    at += length;
  }
  return std::nullopt;
}

std::optional<ImageHeader> png_header(std::span<const unsigned char> bytes) {
  // Signature (8), then the IHDR chunk: length (4), "IHDR", width (4), height (4).
  constexpr std::array<unsigned char, 4> kIhdr = {'I', 'H', 'D', 'R'};
  if (bytes.size() < 24) return std::nullopt;
  for (std::size_t i = 0; i < kIhdr.size(); ++i) {
    if (bytes[12 + i] != kIhdr[i]) return std::nullopt;
  }
  const std::uint32_t width = read_be(bytes, 16, 4);
  const std::uint32_t height = read_be(bytes, 20, 4);
  // PNG caps each side at 2^31 - 1; anything that does not fit an int is refused here.
  if (width == 0 || height == 0 || width > 0x7FFFFFFFu || height > 0x7FFFFFFFu) return std::nullopt;
  return ImageHeader{ImageHeader::Format::kPng, static_cast<int>(width), static_cast<int>(height)};
}

}  // namespace

std::optional<ImageHeader> read_image_header(std::span<const unsigned char> bytes) {
  constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P',  'N',  'G',
                                                          0x0D, 0x0A, 0x1A, 0x0A};
  if (bytes.size() >= 2 && bytes[0] == 0xFF && bytes[1] == 0xD8) return jpeg_header(bytes);
  if (bytes.size() >= kPngSignature.size() &&
      std::equal(kPngSignature.begin(), kPngSignature.end(), bytes.begin())) {
    return png_header(bytes);
  }
  return std::nullopt;
}

cv::Mat decode_image(std::span<const unsigned char> bytes, const ImageDecodeOptions& options) {
  if (options.max_side_px < 1 || options.max_pixels < 1) {
    throw std::invalid_argument("ImageDecodeOptions: max_side_px and max_pixels must be >= 1");
  }
  const std::optional<ImageHeader> header = read_image_header(bytes);
  if (!header) throw ImageDecodeError("not a JPEG or PNG image (or its header is cut short)");
  const std::int64_t pixels = std::int64_t{header->width} * header->height;
  if (header->width > options.max_side_px || header->height > options.max_side_px ||
      pixels > options.max_pixels) {
    throw ImageDecodeError("the image declares " + std::to_string(header->width) + " x " +
                           std::to_string(header->height) + " pixels; at most " +
                           std::to_string(options.max_side_px) + " a side and " +
                           std::to_string(options.max_pixels) + " in all are accepted");
  }
  const std::vector<unsigned char> buffer(bytes.begin(), bytes.end());
  cv::Mat image;
  try {
    image = cv::imdecode(buffer, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    image.release();  // OpenCV's message names its internals; the reason below is the user's.
  }
  if (image.empty()) throw ImageDecodeError("the image data is corrupt and cannot be decoded");
  return image;
}

}  // namespace vlpg
