#include "core/perception/frame_embedding.h"

namespace vlpg {

FrameEmbedding pixel_embedding(const Encoder& encoder) {
  return [&encoder](const CameraFrame& frame) -> std::optional<std::vector<float>> {
    if (frame.bgr.empty()) return std::nullopt;
    return encoder.encode_image(frame.bgr);
  };
}

}  // namespace vlpg
