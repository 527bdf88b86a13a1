#ifndef VLPG_CORE_NAV_EXPLORATION_CALLBACKS_H_
#define VLPG_CORE_NAV_EXPLORATION_CALLBACKS_H_

#include <functional>

#include "core/graph/pose_graph.h"
#include "core/nav/exploration_progress.h"
#include "core/perception/camera_frame.h"

namespace vlpg {

// Where exploration hands its output; any may be empty.
struct ExplorationCallbacks {
  // Offered a VLPG node (the frame's stamp and camera pose, its embedding valid for the call
  // only) every node period; returns whether it was inserted (the novelty rule is the caller's).
  std::function<bool(const NodeInput&)> on_node;
  // With no FrameEmbedding given to the controller: handed every node period's new frame
  // instead of on_node, for the caller to embed and offer (a service hands it to a worker).
  std::function<void(const CameraFrame&)> on_frame;
  std::function<void(const ExplorationProgress&)> on_progress;
  // Shown the node period's frame; true stops exploration (ExplorationStop::kStoppedByView),
  // e.g. when a detector found its object.
  std::function<bool(const CameraFrame&)> stop_on_frame;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_EXPLORATION_CALLBACKS_H_
