#include "server/robot/remote_robot.h"

#include <gtest/gtest.h>

#include <memory>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "server/robot/remote_robot_driver.h"

namespace vlpg::server::robot {
namespace {

using nlohmann::json;

// A connection that records what the link sends.
class RecordingConnection : public RobotConnection {
 public:
  void send(std::string message, bool latest_only) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    sent_.push_back(json::parse(message));
    latest_only_.push_back(latest_only);
  }
  void close(std::uint16_t, std::string) override {}
  std::vector<std::string> ops() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const json& m : sent_) out.push_back(m["op"]);
    return out;
  }
  json last() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return sent_.back();
  }
  bool last_latest_only() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return latest_only_.back();
  }
  void clear() {
    const std::lock_guard<std::mutex> lock(mutex_);
    sent_.clear();
    latest_only_.clear();
  }

 private:
  mutable std::mutex mutex_;
  std::vector<json> sent_;
  std::vector<bool> latest_only_;
};

class RemoteRobotTest : public ::testing::Test {
 protected:
  RobotLink link_;
  OccupancyGrid fallback_{10, 10, 0.1, {0, 0, 0}, std::vector<std::int8_t>(100, 0)};
  std::shared_ptr<RecordingConnection> connection_ = std::make_shared<RecordingConnection>();

  void odometry(double stamp, double x) {
    link_.receive(connection_.get(), Odometry{stamp, {{x, 0.0, 0.0}, 0.1, 0.0}, std::nullopt});
  }
};

TEST_F(RemoteRobotTest, SnapshotsAreTheRobotsStateAndClock) {
  RemoteRobot robot(link_, fallback_);
  ASSERT_EQ(link_.attach(connection_, Hello{"r", 1, {false, true}, false}), 1u);
  odometry(4.5, 0.5);
  robot.refresh();
  EXPECT_EQ(robot.now_s(), 4.5);
  EXPECT_EQ(robot.state().pose.x, 0.5);
  EXPECT_EQ(&robot.occupancy(), &fallback_);  // No map from the robot yet.
  link_.receive(connection_.get(),
                MapUpdate{4.6, OccupancyGrid(4, 4, 0.1, {}, std::vector<std::int8_t>(16, 0))});
  odometry(4.6, 0.6);
  EXPECT_EQ(robot.state().pose.x, 0.5);  // Unchanged until the next refresh.
  robot.refresh();
  EXPECT_EQ(robot.occupancy().width(), 4);
  EXPECT_EQ(robot.occupancy_version(), 1u);
  EXPECT_EQ(robot.now_s(), 4.6);
}

TEST_F(RemoteRobotTest, ObserveAsksForThePhraseAndReportsOnlyItsDetections) {
  RemoteRobot robot(link_, fallback_);
  link_.attach(connection_, Hello{"r", 1, {false, true}, false});
  odometry(1.0, 0.0);
  robot.refresh();
  EXPECT_FALSE(robot.observe("stove").detection);
  EXPECT_EQ(connection_->last(), (json{{"op", "detect"}, {"object", "stove"}}));
  link_.receive(connection_.get(),
                DetectionReport{1.1, "tv", {}, Detection{1, 2, 3, 4, 0.9, "tv"}});
  robot.refresh();
  EXPECT_FALSE(robot.observe("stove").detection);  // A report for another phrase.
  link_.receive(connection_.get(),
                DetectionReport{1.2, "stove", {1, 1, 0}, Detection{1, 2, 3, 4, 0.9, "stove"}});
  robot.refresh();
  const RobotObservation seen = robot.observe("stove");
  ASSERT_TRUE(seen.detection);
  EXPECT_EQ(seen.stamp_s, 1.2);
  EXPECT_EQ(seen.camera_pose.x, 1.0);

  // The robot reconnects: it is told the phrase again.
  link_.detach(connection_.get());
  auto again = std::make_shared<RecordingConnection>();
  ASSERT_EQ(link_.attach(again, Hello{"r", 1, {false, true}, false}), 2u);
  robot.refresh();
  EXPECT_EQ(again->last(), (json{{"op", "detect"}, {"object", "stove"}}));
}

TEST_F(RemoteRobotTest, CommandsGoalsAndOneStop) {
  RemoteRobot robot(link_, fallback_);
  link_.attach(connection_, Hello{"r", 1, {true, true}, false});
  robot.refresh();
  connection_->clear();
  robot.command_velocity({0.2, 0.1});
  EXPECT_EQ(connection_->last()["op"], "cmd_vel");
  EXPECT_TRUE(connection_->last_latest_only());
  robot.navigate_to({1, 2, 0});
  EXPECT_EQ(connection_->last()["goal_id"], 1);
  EXPECT_EQ(robot.navigation_status(), NavigationStatus::kActive);
  link_.receive(connection_.get(), NavigationFeedback{1, NavigationStatus::kSucceeded, 0.0});
  robot.refresh();
  EXPECT_EQ(robot.navigation_status(), NavigationStatus::kSucceeded);
  robot.navigate_to({3, 2, 0});  // A newer goal is active until its own result.
  EXPECT_EQ(robot.navigation_status(), NavigationStatus::kActive);
  connection_->clear();
  robot.stop();
  robot.stop();  // Idle cycles call stop() every period: the robot hears it once.
  EXPECT_EQ(connection_->ops(), (std::vector<std::string>{"cancel_goal", "stop"}));
}

TEST_F(RemoteRobotTest, OneRobotAtATimeAndDisconnectsEndTheWait) {
  auto other = std::make_shared<RecordingConnection>();
  EXPECT_EQ(link_.attach(connection_, Hello{"a", 1, {false, true}, false}), 1u);
  EXPECT_FALSE(link_.attach(other, Hello{"b", 1, {false, true}, false}));
  link_.receive(other.get(), Odometry{});  // Not the attached robot's: ignored.
  EXPECT_EQ(link_.snapshot().odometry_count, 0u);
  EXPECT_EQ(link_.status().rejected, 1u);

  RemoteRobotDriver driver(link_, fallback_, nullptr, std::chrono::seconds(20));
  EXPECT_EQ(driver.unavailable_reason(), "the robot has sent no odometry yet");
  odometry(1.0, 0.0);
  EXPECT_FALSE(driver.unavailable_reason());
  EXPECT_TRUE(driver.cycle());  // The odometry is newer than the driver's snapshot.
  // The robot drops while the worker waits for its next odometry: the wait ends then, not
  // after max_wait.
  const auto start = std::chrono::steady_clock::now();
  std::thread dropper([this] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    link_.detach(connection_.get());
  });
  EXPECT_FALSE(driver.cycle());
  dropper.join();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_EQ(driver.unavailable_reason(), "no robot connected");
  EXPECT_EQ(driver.session(), 0u);
  // With no robot at all, a cycle waits its max_wait (the worker does not spin).
  RemoteRobotDriver idle(link_, fallback_, nullptr, std::chrono::milliseconds(200));
  const auto idle_start = std::chrono::steady_clock::now();
  EXPECT_FALSE(idle.cycle());
  EXPECT_GE(std::chrono::steady_clock::now() - idle_start, std::chrono::milliseconds(190));
}

TEST_F(RemoteRobotTest, LatestFrameDecodesTheNewestJpegOnceAndKeepsItThroughBadOnes) {
  RemoteRobot robot(link_, fallback_);
  ASSERT_EQ(link_.attach(connection_, Hello{"r", 1, {false, true}, false}), 1u);
  odometry(1.0, 0.5);
  robot.refresh();
  EXPECT_FALSE(robot.latest_frame().has_value());  // No frame yet.
  std::vector<unsigned char> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 200, 30)), jpeg));
  link_.receive(connection_.get(), Frame{0.9, std::string(jpeg.begin(), jpeg.end()), std::nullopt});
  robot.refresh();
  const std::optional<CameraFrame> frame = robot.latest_frame();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->bgr.cols, 64);
  EXPECT_EQ(frame->bgr.rows, 48);
  EXPECT_EQ(frame->bgr.type(), CV_8UC3);
  EXPECT_EQ(frame->stamp_s, 0.9);
  EXPECT_EQ(frame->camera_pose.x, 0.5);  // The snapshot's odometry pose.
  EXPECT_EQ(frame->privileged, nullptr);
  link_.receive(connection_.get(), Frame{1.1, "not a jpeg", std::nullopt});
  robot.refresh();
  const std::optional<CameraFrame> kept = robot.latest_frame();
  ASSERT_TRUE(kept.has_value());
  EXPECT_EQ(kept->sequence, frame->sequence);
  EXPECT_EQ(kept->stamp_s, 0.9);
}

// Boxes of 'label' with the frame's green value / 255 as score (a stand-in for CLIP's).
class GreenDetector final : public Detector {
 public:
  std::optional<Detection> detect(const cv::Mat& frame, std::string_view phrase) const override {
    Detection d;
    d.label = std::string(phrase);
    d.score = frame.at<cv::Vec3b>(0, 0)[1] / 255.0;
    return d;
  }
};

std::string jpeg_of(int green) {
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, green, 0)), jpeg);
  return std::string(jpeg.begin(), jpeg.end());
}

TEST_F(RemoteRobotTest, APixelsOnlyRobotsFramesAreDetectedByTheServiceWithTheirPoseAtCapture) {
  DetectionWorker worker(std::make_shared<GreenDetector>(), {});
  RemoteRobot robot(link_, fallback_, &worker);
  ASSERT_EQ(link_.attach(connection_, Hello{"r", 1, {false, true}, false}), 1u);
  odometry(1.0, 0.5);
  link_.receive(connection_.get(), Frame{0.95, jpeg_of(200), Pose2{0.4, 0.1, 0.2}});
  odometry(1.1, 0.6);  // The robot moved on since the frame.
  robot.refresh();
  RobotObservation seen = robot.observe("stove");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!seen.detection && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    seen = robot.observe("stove");
  }
  ASSERT_TRUE(seen.detection);
  EXPECT_NEAR(seen.detection->score, 200 / 255.0, 0.02);
  EXPECT_EQ(seen.detection->label, "stove");
  EXPECT_DOUBLE_EQ(seen.stamp_s, 0.95);       // The frame's stamp and pose at capture ...
  EXPECT_DOUBLE_EQ(seen.camera_pose.x, 0.4);  // ... not the odometry's now.
  for (const std::string& op : connection_->ops()) EXPECT_NE(op, "detect") << "no boxes asked for";
  EXPECT_EQ(worker.stats().detected, 1u);
}

TEST_F(RemoteRobotTest, ARobotThatSendsItsOwnBoxesKeepsThatPath) {
  DetectionWorker worker(std::make_shared<GreenDetector>(), {});
  RemoteRobot robot(link_, fallback_, &worker);
  ASSERT_EQ(link_.attach(connection_, Hello{"r", 1, {false, true}, true}), 1u);
  odometry(1.0, 0.5);
  link_.receive(connection_.get(), Frame{0.95, jpeg_of(200), std::nullopt});
  robot.refresh();
  EXPECT_FALSE(robot.observe("stove").detection);
  EXPECT_EQ(connection_->last()["op"], "detect");
  Detection box;
  box.score = 0.7;
  link_.receive(connection_.get(), DetectionReport{1.05, "stove", Pose2{1, 2, 0}, box});
  robot.refresh();
  const RobotObservation seen = robot.observe("stove");
  ASSERT_TRUE(seen.detection);
  EXPECT_DOUBLE_EQ(seen.detection->score, 0.7);
  EXPECT_EQ(worker.stats().offered, 0u);
}

TEST_F(RemoteRobotTest, StaleStampsAreDroppedAndUndecodableFramesCounted) {
  RemoteRobot robot(link_, fallback_);
  ASSERT_EQ(link_.attach(connection_, Hello{"r", 1, {false, true}, false}), 1u);
  odometry(2.0, 0.5);
  EXPECT_FALSE(
      link_.receive(connection_.get(), Odometry{1.5, {{9.0, 0.0, 0.0}, 0.0, 0.0}, std::nullopt}));
  robot.refresh();
  EXPECT_DOUBLE_EQ(robot.state().pose.x, 0.5) << "the stale odometry changed nothing";
  EXPECT_DOUBLE_EQ(robot.now_s(), 2.0);
  EXPECT_TRUE(link_.receive(connection_.get(), Frame{2.0, jpeg_of(10), std::nullopt}));
  robot.refresh();
  ASSERT_TRUE(robot.latest_frame());
  EXPECT_FALSE(link_.receive(connection_.get(), Frame{1.9, jpeg_of(20), std::nullopt}));
  EXPECT_TRUE(
      link_.receive(connection_.get(), Frame{2.1, "\xff\xd8\xff not a jpeg", std::nullopt}));
  robot.refresh();
  const std::optional<CameraFrame> frame = robot.latest_frame();
  ASSERT_TRUE(frame);
  EXPECT_DOUBLE_EQ(frame->stamp_s, 2.0);  // The last good one.
  const RobotLinkStatus status = link_.status();
  EXPECT_EQ(status.stale_messages, 2u);
  EXPECT_EQ(status.undecodable_frames, 1u);
  // A new session is another clock: its first stamps are not stale.
  link_.detach(connection_.get());
  ASSERT_EQ(link_.attach(connection_, Hello{"r", 1, {false, true}, false}), 2u);
  EXPECT_TRUE(
      link_.receive(connection_.get(), Odometry{0.1, {{1.0, 0.0, 0.0}, 0.0, 0.0}, std::nullopt}));
}

}  // namespace
}  // namespace vlpg::server::robot
