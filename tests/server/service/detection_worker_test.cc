// DetectionWorker: the detector runs on its own thread on the newest frame only; offer() and
// latest() never wait for it, so a detector slower than the control rate slows detections,
// not the control cycle.
#include "server/service/detection_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace vlpg::server {
namespace {

using std::chrono::milliseconds;
using SteadyClock = std::chrono::steady_clock;

// Returns a box whose score is the frame's first pixel / 255; when 'gated', each call waits
// until release() lets it through, then sleeps 'delay'; "explode" throws.
class GatedDetector final : public Detector {
 public:
  explicit GatedDetector(bool gated = true, milliseconds delay = milliseconds(0))
      : delay_(delay), gated_(gated) {}

  std::optional<Detection> detect(const cv::Mat& frame, std::string_view phrase) const override {
    {
      std::unique_lock lock(mutex_);
      ++started_;
      changed_.notify_all();
      if (gated_) changed_.wait(lock, [this] { return released_ > 0; });
      if (gated_) --released_;
      seen_.push_back(frame.at<cv::Vec3b>(0, 0)[0]);
    }
    std::this_thread::sleep_for(delay_);
    if (phrase == "explode") throw std::runtime_error("detector bug");
    Detection d;
    d.score = frame.at<cv::Vec3b>(0, 0)[0] / 255.0;
    return d;
  }
  void release(int n = 1) {
    const std::lock_guard lock(mutex_);
    released_ += n;
    changed_.notify_all();
  }
  // Waits until 'n' calls have started.
  bool wait_started(int n) const {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(5), [&] { return started_ >= n; });
  }
  std::vector<int> seen() const {
    const std::lock_guard lock(mutex_);
    return seen_;
  }

 private:
  milliseconds delay_;
  bool gated_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  mutable int started_ = 0;
  mutable int released_ = 0;
  mutable std::vector<int> seen_;
};

CameraFrame frame(std::uint64_t sequence, double stamp_s, int pixel) {
  CameraFrame f;
  f.sequence = sequence;
  f.stamp_s = stamp_s;
  f.camera_pose = Pose2{stamp_s, 1.0, 0.5};
  f.bgr = cv::Mat(4, 4, CV_8UC3, cv::Scalar(pixel, 0, 0));
  return f;
}

// Polls 'pred' for up to 5 s.
template <typename Pred>
bool eventually(Pred pred) {
  const auto deadline = SteadyClock::now() + std::chrono::seconds(5);
  while (SteadyClock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(milliseconds(1));
  }
  return pred();
}

TEST(DetectionWorkerTest, DetectsTheNewestFrameOnlyAndReturnsItsStampAndPose) {
  auto detector = std::make_shared<GatedDetector>();
  DetectionWorker worker(detector, {});
  EXPECT_FALSE(worker.latest("stove"));
  worker.offer(frame(1, 0.1, 10), "stove");
  ASSERT_TRUE(detector->wait_started(1));
  // While frame 1 is in the detector, frames 2..4 arrive: 2 and 3 are replaced, never queued.
  worker.offer(frame(2, 0.2, 20), "stove");
  worker.offer(frame(3, 0.3, 30), "stove");
  worker.offer(frame(4, 0.4, 40), "stove");
  detector->release();
  ASSERT_TRUE(detector->wait_started(2));
  detector->release();
  ASSERT_TRUE(eventually([&] { return worker.stats().detected == 2; }));
  EXPECT_EQ(detector->seen(), (std::vector<int>{10, 40}));
  const std::optional<RobotObservation> seen = worker.latest("stove");
  ASSERT_TRUE(seen && seen->detection);
  EXPECT_DOUBLE_EQ(seen->stamp_s, 0.4);  // The stamp and pose of the frame it came from.
  EXPECT_DOUBLE_EQ(seen->camera_pose.x, 0.4);
  EXPECT_NEAR(seen->detection->score, 40 / 255.0, 1e-9);
  const DetectionWorkerStats stats = worker.stats();
  EXPECT_EQ(stats.offered, 4u);
  EXPECT_EQ(stats.replaced, 2u);
  EXPECT_FALSE(worker.latest("television")) << "a result is for its phrase only";
}

TEST(DetectionWorkerTest, ASlowDetectorNeverBlocksTheControlCycle) {
  // 150 ms per frame against a 10 Hz control cycle offering a new frame every cycle.
  auto detector = std::make_shared<GatedDetector>(false, milliseconds(150));
  DetectionWorker worker(detector, {});
  double worst_cycle_s = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const auto start = SteadyClock::now();
    worker.offer(frame(static_cast<std::uint64_t>(k), 0.1 * k, k), "stove");
    (void)worker.latest("stove");
    worst_cycle_s =
        std::max(worst_cycle_s, std::chrono::duration<double>(SteadyClock::now() - start).count());
    std::this_thread::sleep_for(milliseconds(10));  // The rest of a (fast) control cycle.
  }
  EXPECT_LT(worst_cycle_s, 0.02) << "offer() and latest() must not wait for the detector";
  ASSERT_TRUE(eventually([&] { return worker.stats().detected >= 2; }));
  const DetectionWorkerStats stats = worker.stats();
  EXPECT_LT(stats.detected, 6u);  // ~0.2 s of offers / 0.15 s per detection, plus the last.
  EXPECT_GT(stats.replaced, 10u);
  EXPECT_GE(stats.last_detect_s, 0.14);
}

TEST(DetectionWorkerTest, RateLimitSkipsFramesByTheirStamps) {
  auto detector = std::make_shared<GatedDetector>(false);
  DetectionWorker worker(detector, {2.0});
  // 2 s of robot time at 10 frames per second, waiting for each: 2 Hz keeps 0.0, 0.5, 1.0, 1.5.
  for (int k = 0; k < 20; ++k) {
    worker.offer(frame(static_cast<std::uint64_t>(k + 1), 0.1 * k, k), "stove");
    ASSERT_TRUE(eventually([&] {
      const DetectionWorkerStats s = worker.stats();
      return s.detected + s.rate_limited == static_cast<std::uint64_t>(k + 1);
    }));
  }
  const DetectionWorkerStats stats = worker.stats();
  EXPECT_EQ(stats.detected, 4u);
  EXPECT_EQ(stats.rate_limited, 16u);
  EXPECT_EQ(detector->seen(), (std::vector<int>{0, 5, 10, 15}));
}

TEST(DetectionWorkerTest, RepeatsFailuresAndNewPhrasesAreHandled) {
  auto detector = std::make_shared<GatedDetector>(false);
  DetectionWorker worker(detector, {});
  worker.offer(frame(1, 0.1, 50), "stove");
  worker.offer(frame(1, 0.1, 50), "stove");  // The same frame again: no new work.
  ASSERT_TRUE(eventually([&] { return worker.stats().detected == 1; }));
  EXPECT_EQ(worker.stats().offered, 1u);
  worker.offer(frame(1, 0.1, 50), "explode");  // Same frame, new phrase: detected again.
  ASSERT_TRUE(eventually([&] { return worker.stats().failed == 1; }));
  EXPECT_FALSE(worker.latest("explode"));
  worker.offer(frame(2, 0.2, 60), "sofa");  // The worker survived its detector's throw.
  ASSERT_TRUE(eventually([&] { return worker.latest("sofa").has_value(); }));
  EXPECT_FALSE(worker.latest("stove")) << "a result of the previous phrase is not kept";
  worker.offer(CameraFrame{}, "sofa");  // No pixels: nothing to detect.
  EXPECT_EQ(worker.stats().offered, 3u);
}

TEST(DetectionWorkerTest, RejectsBadOptions) {
  auto detector = std::make_shared<GatedDetector>(false);
  EXPECT_THROW(DetectionWorker(detector, {-1.0}), std::invalid_argument);
  EXPECT_THROW(DetectionWorker(nullptr, {}), std::invalid_argument);
}

}  // namespace
}  // namespace vlpg::server
