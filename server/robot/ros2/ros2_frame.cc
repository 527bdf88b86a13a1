#include "server/robot/ros2/ros2_frame.h"

#include <opencv2/imgproc.hpp>
#include <span>
#include <string>

#include "core/perception/image_decode.h"

namespace vlpg::server::robot::ros2 {
namespace {

cv::Mat raw_image(const Image& m) {
  int type = 0;
  int channels = 0;
  int conversion = -1;
  if (m.encoding == "bgr8") {
    type = CV_8UC3;
    channels = 3;
  } else if (m.encoding == "rgb8") {
    type = CV_8UC3;
    channels = 3;
    conversion = cv::COLOR_RGB2BGR;
  } else if (m.encoding == "mono8") {
    type = CV_8UC1;
    channels = 1;
    conversion = cv::COLOR_GRAY2BGR;
  } else {
    throw Ros2MessageError("image encoding '" + m.encoding + "' is not rgb8, bgr8 or mono8");
  }
  const std::size_t row = static_cast<std::size_t>(m.width) * channels;
  if (m.width == 0 || m.height == 0 || m.step < row ||
      m.data.size() < static_cast<std::size_t>(m.step) * m.height) {
    throw Ros2MessageError("image of " + std::to_string(m.width) + " x " +
                           std::to_string(m.height) + " (step " + std::to_string(m.step) +
                           ") carries " + std::to_string(m.data.size()) + " bytes");
  }
  const cv::Mat view(static_cast<int>(m.height), static_cast<int>(m.width), type,
                     const_cast<char*>(m.data.data()), m.step);
  cv::Mat bgr;
  if (conversion < 0) {
    bgr = view.clone();
  } else {
    cv::cvtColor(view, bgr, conversion);
  }
  return bgr;
}

}  // namespace

cv::Mat decode_frame(const RawFrame& frame) {
  if (frame.image) return raw_image(*frame.image);
  if (!frame.compressed) throw Ros2MessageError("no image in the frame");
  const std::string& data = frame.compressed->data;
  return decode_image(std::span<const unsigned char>(
      reinterpret_cast<const unsigned char*>(data.data()), data.size()));
}

}  // namespace vlpg::server::robot::ros2
