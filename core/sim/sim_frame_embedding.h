#ifndef VLPG_CORE_SIM_SIM_FRAME_EMBEDDING_H_
#define VLPG_CORE_SIM_SIM_FRAME_EMBEDDING_H_

#include <cstdint>

#include "core/perception/frame_embedding.h"
#include "core/sim/sim_encoder.h"

namespace vlpg {

// The simulated encoder's FrameEmbedding: a frame's SimCameraView embedded by encode_view(), its
// noise seeded 'seed' + the frame's sequence (so one run repeats); nullopt for a frame without a
// simulated view. 'encoder' must outlive the result.
FrameEmbedding sim_view_embedding(const SimEncoder& encoder, std::uint64_t seed);

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_SIM_FRAME_EMBEDDING_H_
