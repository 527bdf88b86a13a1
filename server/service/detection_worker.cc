#include "server/service/detection_worker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/options/option_checks.h"

namespace vlpg::server {

using SteadyClock = std::chrono::steady_clock;

namespace {

// Weight of the newest interval in the smoothed detection rate (~10 detections' memory).
constexpr double kRateSmoothing = 0.1;
// A longer gap between two detections is a pause (no mission, no frames), not a rate.
constexpr double kRatePauseS = 5.0;

double seconds_between(SteadyClock::time_point from, SteadyClock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

void DetectionWorkerOptions::validate() const {
  const OptionChecks checks("DetectionWorkerOptions");
  checks.require(std::isfinite(rate_hz) && rate_hz >= 0.0, "rate_hz", rate_hz, ">= 0");
}

DetectionWorker::DetectionWorker(std::shared_ptr<const Detector> detector,
                                 DetectionWorkerOptions options)
    : detector_(std::move(detector)), options_((options.validate(), options)) {
  if (!detector_) throw std::invalid_argument("DetectionWorker: detector is null");
  thread_ = std::thread([this] { run(); });
}

DetectionWorker::~DetectionWorker() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void DetectionWorker::offer(const CameraFrame& frame, std::string_view object_phrase) {
  if (frame.bgr.empty()) return;
  {
    const std::lock_guard lock(mutex_);
    if (frame.sequence == last_sequence_ && object_phrase == last_phrase_) return;
    ++stats_.offered;
    const bool same_phrase = object_phrase == last_phrase_;
    last_sequence_ = frame.sequence;
    if (!same_phrase) {
      last_phrase_ = std::string(object_phrase);
      last_accepted_stamp_s_.reset();
    }
    // A stamp before the last accepted one is another clock (a reconnected robot): no limit.
    if (options_.rate_hz > 0.0 && last_accepted_stamp_s_ &&
        frame.stamp_s >= *last_accepted_stamp_s_ &&
        frame.stamp_s < *last_accepted_stamp_s_ + 1.0 / options_.rate_hz) {
      ++stats_.rate_limited;
      return;
    }
    last_accepted_stamp_s_ = frame.stamp_s;
    if (pending_) ++stats_.replaced;
    pending_ = Job{frame, last_phrase_, SteadyClock::now()};
  }
  wake_.notify_one();
}

std::optional<RobotObservation> DetectionWorker::latest(std::string_view object_phrase) const {
  const std::lock_guard lock(mutex_);
  if (!result_ || result_phrase_ != object_phrase) return std::nullopt;
  return result_;
}

DetectionWorkerStats DetectionWorker::stats() const {
  const std::lock_guard lock(mutex_);
  return stats_;
}

void DetectionWorker::run() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      job = std::move(*pending_);
      pending_.reset();
    }
    const SteadyClock::time_point start = SteadyClock::now();
    try {
      std::optional<Detection> detection = detector_->detect(job.frame.bgr, job.phrase);
      finish(job, std::move(detection), seconds_between(start, SteadyClock::now()));
    } catch (const std::exception&) {  // A detector's bug must not end the service's detection.
      const std::lock_guard lock(mutex_);
      ++stats_.failed;
    }
  }
}

void DetectionWorker::finish(const Job& job, std::optional<Detection> detection, double detect_s) {
  const SteadyClock::time_point now = SteadyClock::now();
  const std::lock_guard lock(mutex_);
  ++stats_.detected;
  stats_.last_detect_s = detect_s;
  stats_.last_latency_s = seconds_between(job.offered, now);
  if (last_done_ && seconds_between(*last_done_, now) < kRatePauseS) {
    // The interval is smoothed, not its inverse: bursts of frames would bias a mean of rates.
    const double interval = std::max(1e-6, seconds_between(*last_done_, now));
    mean_interval_s_ = mean_interval_s_ == 0.0
                           ? interval
                           : mean_interval_s_ + kRateSmoothing * (interval - mean_interval_s_);
    stats_.rate_hz = 1.0 / mean_interval_s_;
  }
  last_done_ = now;
  // A result for a phrase no longer asked for is of no use to latest().
  if (job.phrase != last_phrase_) return;
  result_ = RobotObservation{job.frame.stamp_s, job.frame.camera_pose, std::move(detection)};
  result_phrase_ = job.phrase;
}

}  // namespace vlpg::server
