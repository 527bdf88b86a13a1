#ifndef VLPG_CORE_PERCEPTION_CAMERA_FRAME_H_
#define VLPG_CORE_PERCEPTION_CAMERA_FRAME_H_

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "core/geometry/pose2.h"

namespace vlpg {

// What only a simulator knows about a frame (what the camera really sees, not its pixels). The
// simulated encoder and detector read their own subtype of it; everything else ignores it, so
// nothing in the control path depends on ground truth.
struct PrivilegedView {
  virtual ~PrivilegedView() = default;
};

// The robot's latest camera observation.
struct CameraFrame {
  std::uint64_t sequence = 0;  // Increases with every new frame of one robot.
  double stamp_s = 0.0;        // Robot time at capture, s.
  Pose2 camera_pose;           // The robot's estimate of the camera pose at capture, map frame.
  cv::Mat bgr;                 // 8-bit BGR; empty when the robot sends no pixels.
  std::shared_ptr<const PrivilegedView> privileged;  // Simulators only; else null.
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CAMERA_FRAME_H_
