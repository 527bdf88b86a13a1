#include "core/sim/simulated_robot.h"

#include <utility>
#include <vector>

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/sim_camera_view.h"

namespace vlpg {

void SimulatedRobotOptions::validate() const {
  const OptionChecks checks("SimulatedRobotOptions");
  limits.validate();
  robot.validate();
  camera.validate();
  detector.validate();
  if (!estimate_offset.is_finite()) checks.fail("estimate_offset", "must be finite");
  checks.positive(slam_range_m, "slam_range_m");
}

SimulatedRobot::SimulatedRobot(World world, const Pose2& start,
                               const SimulatedRobotOptions& options,
                               std::shared_ptr<const Detector> frame_detector)
    : options_(validated(options)),
      world_(std::make_shared<const World>(std::move(world))),
      camera_(std::make_unique<const ColumnCamera>(*world_, options.camera)),
      detector_(world_->objects, options.detector),
      frame_detector_(std::move(frame_detector)),
      robot_(world_->map, options.limits, options.robot, start),
      clock_(options.robot.control_period_s) {
  if (options_.slam) {
    slam_.emplace(world_->map, options_.slam_range_m);
    slam_->observe(robot_.pose());
  }
}

const OccupancyGrid& SimulatedRobot::occupancy() const {
  return slam_ ? slam_->known() : world_->map;
}

UnicycleState SimulatedRobot::state() const {
  UnicycleState state = robot_.state();
  const Pose2& odometry = robot_.estimated_pose();
  const Pose2& offset = options_.estimate_offset;
  state.pose = {odometry.x + offset.x, odometry.y + offset.y,
                wrap_angle(odometry.theta + offset.theta)};
  return state;
}

RobotObservation SimulatedRobot::observe(std::string_view object_phrase) {
  RobotObservation observation;
  observation.stamp_s = clock_.now_s();
  observation.camera_pose = state().pose;
  if (frame_detector_) {
    observation.detection = frame_detector_->detect(render_frame(), object_phrase);
    ++frames_;
  } else {
    observation.detection =
        detector_.detect_view(view(), *world_, object_phrase, options_.detector_seed + frames_++);
  }
  return observation;
}

std::optional<CameraFrame> SimulatedRobot::latest_frame() const {
  CameraFrame frame;
  frame.sequence = static_cast<std::uint64_t>(clock_.ticks());
  frame.stamp_s = clock_.now_s();
  frame.camera_pose = state().pose;
  auto privileged = std::make_shared<SimCameraView>();
  privileged->world = world_;
  if (options_.frame_pixels) {
    std::vector<ColumnSpan> spans;
    privileged->view = camera_->render_view(robot_.pose(), spans);
    frame.bgr = vlpg::render_frame(privileged->view, spans, *world_);
  } else {
    privileged->view = camera_->render_view(robot_.pose());
  }
  frame.privileged = std::move(privileged);
  return frame;
}

void SimulatedRobot::navigate_to(const Pose2& goal) {
  throw std::logic_error("SimulatedRobot has no navigation stack (capability cmd_vel only); goal " +
                         std::to_string(goal.x) + ", " + std::to_string(goal.y));
}

SimRobotStep SimulatedRobot::step() {
  const SimRobotStep step = robot_.step(command_);
  clock_.advance();
  if (slam_ && slam_->observe(robot_.pose()) > 0) ++map_version_;
  return step;
}

cv::Mat SimulatedRobot::render_frame() const {
  std::vector<ColumnSpan> spans;
  const CameraView v = camera_->render_view(robot_.pose(), spans);
  return vlpg::render_frame(v, spans, *world_);
}

}  // namespace vlpg
