#include "server/robot/remote_robot.h"

#include "core/perception/image_decode.h"

namespace vlpg::server::robot {

RemoteRobot::RemoteRobot(RobotLink& link, const OccupancyGrid& fallback_map,
                         DetectionWorker* detections)
    : link_(link), fallback_map_(fallback_map), detections_(detections) {}

void RemoteRobot::refresh() {
  snapshot_ = link_.snapshot();
  if (snapshot_.session != 0 && snapshot_.session != target_session_) {
    target_session_ = snapshot_.session;
    stopped_ = false;
    if (target_) link_.send(DetectTarget{target_});
  }
}

double RemoteRobot::now_s() const { return snapshot_.odometry ? snapshot_.odometry->stamp_s : 0.0; }

UnicycleState RemoteRobot::state() const {
  return snapshot_.odometry ? snapshot_.odometry->state : UnicycleState{};
}

const OccupancyGrid& RemoteRobot::occupancy() const {
  return snapshot_.map ? *snapshot_.map : fallback_map_;
}

RobotObservation RemoteRobot::observe(std::string_view object_phrase) {
  if (!detections_ || snapshot_.sends_detections) return reported(object_phrase);
  if (const std::optional<CameraFrame> frame = latest_frame()) {
    detections_->offer(*frame, object_phrase);
  }
  if (std::optional<RobotObservation> seen = detections_->latest(object_phrase)) return *seen;
  return {now_s(), state().pose, std::nullopt};
}

RobotObservation RemoteRobot::reported(std::string_view object_phrase) {
  if (target_ != object_phrase) {
    target_ = std::string(object_phrase);
    target_session_ = snapshot_.session;
    link_.send(DetectTarget{target_});
  }
  const std::optional<DetectionReport>& report = snapshot_.detection;
  if (report && report->object == object_phrase) {
    return {report->stamp_s, report->camera_pose, report->detection};
  }
  return {now_s(), state().pose, std::nullopt};
}

std::optional<CameraFrame> RemoteRobot::latest_frame() const {
  const std::shared_ptr<const Frame>& f = snapshot_.frame;
  if (!f || snapshot_.frame_count == frame_count_) return frame_;
  frame_count_ = snapshot_.frame_count;
  const auto* data = reinterpret_cast<const unsigned char*>(f->jpeg.data());
  try {
    CameraFrame frame;
    frame.bgr = decode_image({data, f->jpeg.size()});
    frame.sequence = snapshot_.frame_count;
    frame.stamp_s = f->stamp_s;
    frame.camera_pose = f->camera_pose.value_or(state().pose);
    frame_ = std::move(frame);
  } catch (const ImageDecodeError&) {
    link_.count_undecodable_frame();  // Keeps the last good frame; the next one may decode.
  }
  return frame_;
}

void RemoteRobot::command_velocity(const UnicycleCommand& command) {
  stopped_ = false;
  link_.send(VelocityCommand{command});
}

void RemoteRobot::navigate_to(const Pose2& goal) {
  stopped_ = false;
  link_.send(NavigateToPose{++goal_id_, goal});
}

NavigationStatus RemoteRobot::navigation_status() const {
  if (goal_id_ == 0) return NavigationStatus::kIdle;
  const std::optional<NavigationFeedback>& n = snapshot_.navigation;
  if (!n || n->goal_id != goal_id_) return NavigationStatus::kActive;
  return n->status;
}

void RemoteRobot::stop() {
  if (stopped_) return;  // Idle cycles would repeat it 10 times a second.
  stopped_ = true;
  if (goal_id_ != 0) link_.send(CancelGoal{goal_id_});
  link_.send(Stop{});
}

}  // namespace vlpg::server::robot
