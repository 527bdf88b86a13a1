#include "server/robot/ros2/ros2_robot.h"

#include <cmath>

#include "core/perception/image_decode.h"
#include "server/robot/ros2/ros2_frame.h"

namespace vlpg::server::robot::ros2 {

Ros2Robot::Ros2Robot(Ros2Link& link, const OccupancyGrid& fallback_map, DetectionWorker* detections,
                     const Ros2Options& options)
    : link_(link), fallback_map_(fallback_map), detections_(detections), options_(options) {}

void Ros2Robot::refresh() {
  snapshot_ = link_.snapshot();
  capabilities_ = link_.capabilities();
  if (snapshot_.session != 0 && snapshot_.session != target_session_) {
    target_session_ = snapshot_.session;
    stopped_ = false;
    // A new bridge connection: a goal given to the last one is lost with it.
    if (goal_ && navigation_ == NavigationStatus::kActive) navigation_ = NavigationStatus::kFailed;
    if (target_ && !options_.detections_topic.empty()) link_.publish_detection_target(*target_);
  }
  update_navigation();
}

void Ros2Robot::update_navigation() {
  if (!goal_ || navigation_ != NavigationStatus::kActive) return;
  const UnicycleState& s = snapshot_.state;
  const bool at_rest =
      std::abs(s.v_mps) < options_.rest_speed_mps && std::abs(s.w_radps) < options_.rest_turn_radps;
  if (distance(s.pose, *goal_) <= options_.goal_tolerance_m && at_rest) {
    navigation_ = NavigationStatus::kSucceeded;
  } else if (now_s() - goal_start_s_ > options_.goal_timeout_s) {
    navigation_ = NavigationStatus::kFailed;
  }
}

const OccupancyGrid& Ros2Robot::occupancy() const {
  return snapshot_.map ? *snapshot_.map : fallback_map_;
}

std::optional<CameraFrame> Ros2Robot::latest_frame() const {
  if (!snapshot_.frame) return std::nullopt;
  if (!decoded_ || decoded_->sequence != snapshot_.frame_count) {
    CameraFrame f;
    f.sequence = snapshot_.frame_count;
    f.stamp_s = snapshot_.frame->stamp_s;
    f.camera_pose = snapshot_.frame->camera_pose;
    try {
      f.bgr = decode_frame(*snapshot_.frame);
    } catch (const std::exception&) {  // Ros2MessageError, ImageDecodeError: not an image.
      f.bgr = cv::Mat();
    }
    decoded_ = std::move(f);
  }
  if (decoded_->bgr.empty()) return std::nullopt;
  return decoded_;
}

RobotObservation Ros2Robot::observe(std::string_view object_phrase) {
  if (!options_.detections_topic.empty()) {
    if (target_ != object_phrase) {
      target_ = std::string(object_phrase);
      link_.publish_detection_target(*target_);
    }
    const std::optional<DetectionReport>& report = snapshot_.detection;
    if (report && report->object == object_phrase) {
      return {report->stamp_s, report->camera_pose, report->detection};
    }
    return {now_s(), state().pose, std::nullopt};
  }
  if (!detections_) return {now_s(), state().pose, std::nullopt};
  if (const std::optional<CameraFrame> frame = latest_frame()) {
    detections_->offer(*frame, object_phrase);
  }
  if (std::optional<RobotObservation> seen = detections_->latest(object_phrase)) return *seen;
  return {now_s(), state().pose, std::nullopt};
}

void Ros2Robot::command_velocity(const UnicycleCommand& command) {
  stopped_ = false;
  link_.publish_velocity(command);
}

void Ros2Robot::navigate_to(const Pose2& goal) {
  stopped_ = false;
  goal_ = goal;
  goal_start_s_ = now_s();
  navigation_ = NavigationStatus::kActive;
  link_.publish_goal(goal);
}

void Ros2Robot::stop() {
  if (stopped_) return;  // Idle cycles would repeat it 10 times a second.
  stopped_ = true;
  if (goal_ && navigation_ == NavigationStatus::kActive) {
    // A topic goal cannot be canceled; a goal where the robot stands ends Nav2's drive.
    link_.publish_goal(snapshot_.state.pose);
    navigation_ = NavigationStatus::kIdle;
  }
  if (capabilities_.cmd_vel) link_.publish_velocity({});
}

}  // namespace vlpg::server::robot::ros2
