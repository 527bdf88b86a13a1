#include "server/service/frame_publisher.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "core/perception/detection.h"
#include "core/sim/frame_renderer.h"
#include "server/api/mission_json.h"
#include "server/http/base64.h"

namespace vlpg::server {

std::vector<unsigned char> boxed_jpeg(cv::Mat& frame, const std::optional<Detection>& detection,
                                      int jpeg_quality) {
  if (detection) {
    const Detection& d = *detection;
    draw_box(frame, d.u_min, d.v_min, d.u_max, d.v_max, d.label);
  }
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", frame, jpeg, {cv::IMWRITE_JPEG_QUALITY, jpeg_quality});
  return jpeg;
}

FramePublisher::FramePublisher(std::shared_ptr<http::StreamHub> hub, double period_s,
                               int jpeg_quality)
    : hub_(std::move(hub)), period_s_(period_s), jpeg_quality_(jpeg_quality) {}

void FramePublisher::on_cycle(robot::RobotDriver& driver, double now_s, const MissionRun* run) {
  if (now_s + 1e-9 < next_frame_s_) return;
  next_frame_s_ = now_s + period_s_;
  if (hub_->clients() > 0) publish(driver, now_s, run);
}

void FramePublisher::publish(robot::RobotDriver& driver, double now_s, const MissionRun* run) {
  std::optional<cv::Mat> taken = driver.take_frame();
  if (!taken) return;
  cv::Mat& frame = *taken;
  nlohmann::json data = {{"stamp", now_s}, {"width", frame.cols}, {"height", frame.rows}};
  data["object"] = run ? nlohmann::json(run->object()) : nlohmann::json();
  data["detection"] = nullptr;
  data["pixel_error_px"] = nullptr;
  const std::optional<Detection> detection =
      run ? run->controller().last_detection() : std::nullopt;
  if (detection) {
    data["detection"] = detection_json(*detection);
    data["pixel_error_px"] = pixel_error_px(*detection, frame.cols);
  }
  const std::vector<unsigned char> jpeg = boxed_jpeg(frame, detection, jpeg_quality_);
  data["jpeg"] = http::base64_encode(
      std::string_view(reinterpret_cast<const char*>(jpeg.data()), jpeg.size()));
  hub_->publish(http::StreamTopic::kFrame, data);
}

}  // namespace vlpg::server
