#ifndef VLPG_CORE_NAV_EXPLORATION_CALLBACKS_H_
#define VLPG_CORE_NAV_EXPLORATION_CALLBACKS_H_

#include <functional>

#include "core/geometry/pose2.h"
#include "core/graph/pose_graph.h"
#include "core/nav/exploration_progress.h"
#include "core/sim/camera_view.h"

namespace vlpg {

// Where exploration hands its output; any may be empty.
struct ExplorationCallbacks {
  // Offered a VLPG node (estimated pose, camera embedding valid for the call only) every
  // node period; returns whether it was inserted (the novelty rule is the caller's).
  std::function<bool(const NodeInput&)> on_node;
  std::function<void(const ExplorationProgress&)> on_progress;
  // Shown the camera view from the true pose with the estimated pose every node period; true
  // stops exploration (ExplorationStop::kStoppedByView), e.g. when a detector found its object.
  std::function<bool(const CameraView&, const Pose2& estimated)> stop_on_view;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_EXPLORATION_CALLBACKS_H_
