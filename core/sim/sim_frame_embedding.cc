#include "core/sim/sim_frame_embedding.h"

#include "core/sim/sim_camera_view.h"

namespace vlpg {

FrameEmbedding sim_view_embedding(const SimEncoder& encoder, std::uint64_t seed) {
  return [&encoder, seed](const CameraFrame& frame) -> std::optional<std::vector<float>> {
    const SimCameraView* view = sim_view_of(frame);
    if (view == nullptr) return std::nullopt;
    return encoder.encode_view(view->view, *view->world, seed + frame.sequence);
  };
}

}  // namespace vlpg
