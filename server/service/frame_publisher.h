#ifndef VLPG_SERVER_SERVICE_FRAME_PUBLISHER_H_
#define VLPG_SERVER_SERVICE_FRAME_PUBLISHER_H_

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/perception/detection.h"
#include "server/http/stream_hub.h"
#include "server/robot/robot_driver.h"
#include "server/service/mission_run.h"

namespace vlpg::server {

// 'frame' (8-bit BGR, drawn on) with 'detection' boxed when set, as JPEG of 'jpeg_quality'
// (1..100): the streamed frames and the one a mission ends on look alike.
std::vector<unsigned char> boxed_jpeg(cv::Mat& frame, const std::optional<Detection>& detection,
                                      int jpeg_quality);

// Streams the robot's camera on the "frame" topic as JPEG (base64 in JSON), every
// 'period_s' of robot time and only while a client listens, with the running mission's
// detection box drawn and its pixel error from the image centre.
class FramePublisher {
 public:
  // 'period_s' > 0 and 'jpeg_quality' in 1..100, as MissionServiceOptions validates them.
  FramePublisher(std::shared_ptr<http::StreamHub> hub, double period_s, int jpeg_quality);

  // Called once per control cycle with a new robot state at robot time 'now_s'; 'run' is the
  // running mission, or null.
  void on_cycle(robot::RobotDriver& driver, double now_s, const MissionRun* run);

 private:
  void publish(robot::RobotDriver& driver, double now_s, const MissionRun* run);

  std::shared_ptr<http::StreamHub> hub_;
  double period_s_;
  int jpeg_quality_;
  double next_frame_s_ = 0.0;
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_FRAME_PUBLISHER_H_
