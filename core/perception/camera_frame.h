#ifndef VLPG_CORE_PERCEPTION_CAMERA_FRAME_H_
#define VLPG_CORE_PERCEPTION_CAMERA_FRAME_H_

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "core/geometry/pose2.h"

namespace vlpg {

// What a simulator knows about a frame beyond its pixels (the truth a simulated detector
// reads); real cameras have none.
struct PrivilegedView {
  virtual ~PrivilegedView() = default;
};

// One camera frame and where the robot believed the camera was when it was taken.
struct CameraFrame {
  std::uint64_t sequence = 0;
  double stamp_s = 0.0;
  Pose2 camera_pose;
  cv::Mat bgr;
  std::shared_ptr<const PrivilegedView> privileged;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CAMERA_FRAME_H_
