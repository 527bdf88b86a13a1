#ifndef VLPG_SERVER_SERVICE_DETECTION_WORKER_H_
#define VLPG_SERVER_SERVICE_DETECTION_WORKER_H_

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "core/nav/robot.h"
#include "core/perception/camera_frame.h"
#include "core/perception/detector.h"

namespace vlpg::server {

struct DetectionWorkerOptions {
  // Detections per second of robot time at most: a frame stamped less than 1 / rate_hz after
  // the last one detected is skipped. 0: as fast as the detector goes (every newest frame).
  double rate_hz = 0.0;

  // Throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

// Counters since the worker was made (for /metrics).
struct DetectionWorkerStats {
  std::uint64_t offered = 0;       // New (frame, phrase) pairs handed to offer().
  std::uint64_t detected = 0;      // Of those, run through the detector.
  std::uint64_t replaced = 0;      // Replaced by a newer frame before the detector took them.
  std::uint64_t rate_limited = 0;  // Skipped by rate_hz.
  std::uint64_t failed = 0;        // The detector threw on them.
  double last_detect_s = 0.0;      // Wall time of the last detect() call, s.
  double last_latency_s = 0.0;     // Wall time from offer() to that frame's result, s.
  double rate_hz = 0.0;            // Detections per wall second, smoothed over the last ~10.
};

// Runs the service's Detector on a robot's newest camera frame on its own thread, for the
// phrase of the running mission: offer() hands over the frame (replacing one the detector has
// not taken yet: the latest frame only, never a queue) and latest() returns the newest result
// with the stamp and camera pose of the frame it came from. Neither waits for the detector, so
// a detector slower than the control rate slows detections, not the control cycle. Thread-safe.
class DetectionWorker {
 public:
  // Throws std::invalid_argument for a null 'detector' or bad 'options'.
  DetectionWorker(std::shared_ptr<const Detector> detector, DetectionWorkerOptions options);
  ~DetectionWorker();
  DetectionWorker(const DetectionWorker&) = delete;
  DetectionWorker& operator=(const DetectionWorker&) = delete;

  // Offers 'frame' (8-bit BGR) for 'object_phrase'. A frame whose sequence was already offered
  // for that phrase, or one without pixels, changes nothing.
  void offer(const CameraFrame& frame, std::string_view object_phrase);
  // The newest result for 'object_phrase'; nullopt before the first one of that phrase.
  std::optional<RobotObservation> latest(std::string_view object_phrase) const;
  DetectionWorkerStats stats() const;

 private:
  struct Job {
    CameraFrame frame;
    std::string phrase;
    std::chrono::steady_clock::time_point offered;
  };
  void run();
  void finish(const Job& job, std::optional<Detection> detection, double detect_s);

  std::shared_ptr<const Detector> detector_;
  DetectionWorkerOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::optional<Job> pending_;
  // What offer() last accepted: a repeated (sequence, phrase) is no new work.
  std::uint64_t last_sequence_ = 0;
  std::string last_phrase_;
  std::optional<double> last_accepted_stamp_s_;  // For rate_hz, of last_phrase_.
  std::optional<RobotObservation> result_;
  std::string result_phrase_;
  std::optional<std::chrono::steady_clock::time_point> last_done_;
  double mean_interval_s_ = 0.0;  // Between completed detections, smoothed; 0: none yet.
  DetectionWorkerStats stats_;
  std::thread thread_;  // Last: starts once everything above exists.
};

}  // namespace vlpg::server

#endif  // VLPG_SERVER_SERVICE_DETECTION_WORKER_H_
