// Camera frames handed to the decoder: a robot's "frame" message and POST /api/v1/graph/nodes's
// "jpeg" are decoded by decode_image (header limits, then cv::imdecode), and the image then goes to
// CLIP's preprocessing (core/perception/clip/clip_preprocess). OpenCV's codecs are not instrumented
// here, so the coverage figures are those of the preprocessing; ASan still sees the heap they use.
#include <cstddef>
#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/perception/clip/clip_preprocess.h"
#include "core/perception/image_decode.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // As server/robot/remote_robot_driver and server/api/graph_routes hand the bytes over.
  cv::Mat image;
  try {
    image = vlpg::decode_image({data, size});
  } catch (const vlpg::ImageDecodeError&) {
    return 0;  // Refused with a reason: the only error that may leave it.
  }
  vlpg::fuzz::check(image.type() == CV_8UC3, "IMREAD_COLOR gives 8-bit BGR");
  // A small tower side keeps the resize cheap; the crop and resize logic is the same.
  constexpr int kResolution = 32;
  const vlpg::ClipImage clip = vlpg::clip_preprocess(image, kResolution);
  vlpg::fuzz::check(clip.chw.size() == 3u * kResolution * kResolution,
                    "the preprocessed image is 3 x resolution x resolution");
  return 0;
}
