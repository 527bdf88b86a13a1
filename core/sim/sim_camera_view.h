#ifndef VLPG_CORE_SIM_SIM_CAMERA_VIEW_H_
#define VLPG_CORE_SIM_SIM_CAMERA_VIEW_H_

#include <memory>

#include "core/perception/camera_frame.h"
#include "core/sim/camera_view.h"
#include "core/sim/world.h"

namespace vlpg {

// The simulated camera's privileged view of a frame: what it sees from the true pose, in the
// world it was rendered in (held, so the frame may outlive the robot).
struct SimCameraView final : PrivilegedView {
  CameraView view;
  std::shared_ptr<const World> world;
};

// The simulated view 'frame' carries, or nullptr for a frame without one (a real robot's).
inline const SimCameraView* sim_view_of(const CameraFrame& frame) {
  return dynamic_cast<const SimCameraView*>(frame.privileged.get());
}

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_SIM_CAMERA_VIEW_H_
