#ifndef VLPG_SERVER_ROBOT_ROS2_ROS2_FRAME_H_
#define VLPG_SERVER_ROBOT_ROS2_ROS2_FRAME_H_

#include <opencv2/core.hpp>

#include "server/robot/ros2/ros2_state.h"

namespace vlpg::server::robot::ros2 {

// 'frame' as 8-bit BGR: a CompressedImage (JPEG or PNG, checked and size-limited by
// decode_image) or an Image in rgb8, bgr8 or mono8. Throws Ros2MessageError (or
// ImageDecodeError) naming what it cannot read.
cv::Mat decode_frame(const RawFrame& frame);

}  // namespace vlpg::server::robot::ros2

#endif  // VLPG_SERVER_ROBOT_ROS2_ROS2_FRAME_H_
