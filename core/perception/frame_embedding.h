#ifndef VLPG_CORE_PERCEPTION_FRAME_EMBEDDING_H_
#define VLPG_CORE_PERCEPTION_FRAME_EMBEDDING_H_

#include <functional>
#include <optional>
#include <vector>

#include "core/perception/camera_frame.h"
#include "core/perception/encoder.h"

namespace vlpg {

// How a controller turns a robot's frame into a VLPG embedding; nullopt when the frame holds
// nothing this encoding reads. Whoever holds the perception picks the input: pixels for any
// Encoder (pixel_embedding), the privileged view for the simulated one (core/sim).
using FrameEmbedding = std::function<std::optional<std::vector<float>>(const CameraFrame&)>;

// Embeds frame.bgr with 'encoder' (kept by reference; must outlive the result); nullopt for a
// frame without pixels.
FrameEmbedding pixel_embedding(const Encoder& encoder);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_FRAME_EMBEDDING_H_
