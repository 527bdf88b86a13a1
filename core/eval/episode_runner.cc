#include "core/eval/episode_runner.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "core/eval/sae.h"
#include "core/geometry/angle.h"
#include "core/graph/viewpoint_query.h"
#include "core/nav/detection_approach.h"
#include "core/nav/exploration_controller.h"
#include "core/nav/mission_controller.h"
#include "core/options/option_checks.h"
#include "core/perception/detection.h"
#include "core/perception/query_prompt.h"
#include "core/sim/column_camera.h"
#include "core/sim/sim_camera_view.h"
#include "core/sim/sim_detector.h"
#include "core/sim/simulated_exploration.h"

namespace vlpg {

struct EpisodeRunner::Outcome {
  MissionResult mission;
  std::vector<Pose2> trajectory;  // True poses.
  double path_length_m = 0.0;
  double sim_time_s = 0.0;
  Pose2 final_pose;  // True.
  std::optional<ProbabilityMapSnapshot> probability_map;
  double local_search_s = 0.0;
};

namespace {

using WallClock = std::chrono::steady_clock;

// Mixes the parts of a scenario into one seed, so every method of (object, perturbation, seed)
// meets the same world, start and noise.
std::uint64_t scenario_seed(const EpisodeSpec& spec) {
  std::uint64_t h = spec.seed * 0x9E3779B97F4A7C15ULL;
  h ^= std::hash<std::string>{}(spec.object) + 0x632BE59BD9B4E019ULL + (h << 6) + (h >> 2);
  h ^= static_cast<std::uint64_t>(spec.perturbation) * 0xBF58476D1CE4E5B9ULL;
  return h;
}

// Steps the robot under 'controller' until the mission ends, recording the true trajectory;
// 'observer' (may be empty) sees every cycle.
void drive(MissionController& controller, SimulatedRobot& robot, std::vector<Pose2>& trajectory,
           double& path_length_m, const EpisodeRunner::CycleObserver& observer = {}) {
  while (controller.tick()) {
    const Pose2 before = robot.true_pose();
    robot.step();
    path_length_m += distance(before, robot.true_pose());
    trajectory.push_back(robot.true_pose());
    if (observer) observer(robot, controller);
  }
}

}  // namespace

void EpisodeRunnerOptions::validate() const {
  const OptionChecks checks("EpisodeRunnerOptions");
  mission.validate();
  robot.validate();
  scenario.validate();
  ground_truth.validate();
  frontier.validate();
  checks.positive(approach_distance_m, "approach_distance_m");
  checks.require(trajectory_stride >= 1, "trajectory_stride", trajectory_stride, ">= 1");
}

EpisodeRunner::EpisodeRunner(const World& world, std::string world_name, const PoseGraph& graph,
                             const Encoder& encoder, const Pose2& nominal_start,
                             const EpisodeRunnerOptions& options,
                             std::shared_ptr<const Detector> frame_detector)
    : world_(world),
      world_name_(std::move(world_name)),
      graph_(graph),
      encoder_(encoder),
      nominal_start_(nominal_start),
      options_(options),
      frame_detector_(std::move(frame_detector)) {
  options_.validate();
}

SimulatedRobotOptions EpisodeRunner::robot_options(const Scenario& scenario,
                                                   std::uint64_t seed) const {
  SimulatedRobotOptions o = options_.robot;
  o.estimate_offset = scenario.estimate_offset;
  o.robot.odometry_v_sigma = scenario.odometry_relative_sigma;
  o.robot.odometry_w_sigma = scenario.odometry_relative_sigma;
  o.robot.odometry_xy_sigma_m = scenario.odometry_xy_sigma_m;
  o.robot.odometry_theta_sigma_rad = scenario.odometry_theta_sigma_rad;
  o.robot.seed = seed;
  o.detector_seed = seed ^ 0xD1B54A32D192ED03ULL;
  return o;
}

EpisodeRecord EpisodeRunner::run(const EpisodeSpec& spec) const {
  const WallClock::time_point wall_start = WallClock::now();
  EpisodeRecord e = run(spec, scenario_for(spec), {});
  e.wall_time_s = std::chrono::duration<double>(WallClock::now() - wall_start).count();
  return e;
}

Scenario EpisodeRunner::scenario_for(const EpisodeSpec& spec) const {
  // The nominal initial viewpoint decides where the occluder goes and which instance moves.
  ViewpointQuery query(world_.map, options_.mission.query);
  const std::vector<float> prompt = encoder_.encode_text(object_prompt(spec.object));
  const std::vector<float> other = encoder_.encode_text(other_prompt());
  const ViewpointQueryResult r = query.run(graph_, {encoder_.id(), prompt, other});
  const Pose2 viewpoint = r.clusters.empty() ? nominal_start_ : r.clusters.front().best.pose;
  const ColumnCamera camera(world_, options_.robot.camera);
  const GroundTruthScore seen =
      score_end_pose(world_, camera, viewpoint, spec.object, options_.ground_truth);
  if (!seen.instance) throw ScenarioError("the world holds no \"" + spec.object + "\"");

  return make_scenario(world_, spec.perturbation, static_cast<std::size_t>(*seen.instance),
                       viewpoint, nominal_start_, scenario_seed(spec), options_.scenario,
                       options_.robot.limits.radius_m);
}

EpisodeRecord EpisodeRunner::run(const EpisodeSpec& spec, const Scenario& scenario,
                                 const CycleObserver& observer) const {
  const WallClock::time_point wall_start = WallClock::now();
  const Outcome out = spec.method == EvalMethod::kFrontier ? run_frontier(spec, scenario)
                                                           : run_mission(spec, scenario, observer);

  EpisodeRecord e;
  e.world = world_name_;
  e.method = std::string(to_string(spec.method));
  e.object = spec.object;
  e.perturbation = std::string(to_string(spec.perturbation));
  e.seed = spec.seed;
  const ColumnCamera end_camera(scenario.world, options_.robot.camera);
  const GroundTruthScore gt = score_end_pose(scenario.world, end_camera, out.final_pose,
                                             spec.object, options_.ground_truth);
  const bool timed_out = out.mission.failure == MissionFailure::kTimeout;
  e.success = gt.success && !timed_out;
  if (e.success) {
    e.outcome = "succeeded";
  } else if (out.mission.state == MissionState::kSucceeded) {
    e.outcome = "wrong_object";
  } else {
    e.outcome = std::string(to_string(out.mission.failure));
  }
  if (out.mission.detection) {
    const Detection& d = *out.mission.detection;
    e.pixel_error_px = pixel_error_px(d, options_.robot.camera.image_width);
  }
  e.angular_error_deg = gt.angular_error_deg;
  e.sae_term = sae_term(e.success, gt.angular_error_deg);
  e.path_length_m = out.path_length_m;
  e.sim_time_s = out.sim_time_s;
  e.replans = out.mission.replans;
  e.local_search_s = out.local_search_s;
  e.clusters_tried = out.mission.clusters_tried;
  e.start = scenario.start;
  e.final_pose = out.final_pose;
  for (std::size_t i = 0; i < out.trajectory.size(); ++i) {
    if (i % static_cast<std::size_t>(options_.trajectory_stride) == 0 ||
        i + 1 == out.trajectory.size()) {
      e.trajectory.push_back(out.trajectory[i]);
    }
  }
  e.viewpoints = out.mission.viewpoints;
  e.objects = instance_centers(scenario.world, spec.object);
  e.probability_map = out.probability_map;
  e.wall_time_s = std::chrono::duration<double>(WallClock::now() - wall_start).count();
  return e;
}

EpisodeRunner::Outcome EpisodeRunner::run_mission(const EpisodeSpec& spec, const Scenario& scenario,
                                                  const CycleObserver& observer) const {
  SimulatedRobot robot(scenario.world, scenario.start, robot_options(scenario, scenario_seed(spec)),
                       frame_detector_);
  Outcome out;
  std::optional<double> first_search_s;  // Planning a local search is one cycle; then it drives.
  const auto keep_map = [&](const MissionEvent& event) {
    if (event.probability_map) out.probability_map = event.probability_map;
    if (event.phase == MissionPhase::kLocalSearch && !first_search_s)
      first_search_s = event.stamp_s;
  };
  MissionController controller({&graph_, &world_.map, &encoder_}, robot, spec.object,
                               mission_options_for(spec.method, options_.mission), keep_map);
  out.trajectory.push_back(robot.true_pose());
  controller.start();
  drive(controller, robot, out.trajectory, out.path_length_m, observer);
  out.mission = controller.result();
  out.sim_time_s = robot.now_s();
  out.final_pose = robot.true_pose();
  if (first_search_s) out.local_search_s = out.sim_time_s - *first_search_s;
  return out;
}

EpisodeRunner::Outcome EpisodeRunner::run_frontier(const EpisodeSpec& spec,
                                                   const Scenario& scenario) const {
  SimulatedRobotOptions ro = robot_options(scenario, scenario_seed(spec));
  ro.slam = true;                                // Exploring: the robot maps with its range sensor.
  ro.frame_pixels = frame_detector_ != nullptr;  // Only a frame detector needs the painting.
  const MissionOptions mission = mission_options_for(spec.method, options_.mission);
  const SimDetector detector(scenario.world.objects, ro.detector);
  ExplorationOptions eo = options_.frontier;
  eo.max_robot_time_s = mission.max_duration_s;
  int consecutive = 0;
  std::uint64_t frame_index = 0;
  std::optional<std::pair<Detection, Pose2>> found;
  ExplorationCallbacks callbacks;
  callbacks.stop_on_frame = [&](const CameraFrame& frame) {
    std::optional<Detection> d;
    if (frame_detector_) {
      if (frame.bgr.empty()) return false;
      d = frame_detector_->detect(frame.bgr, spec.object);
    } else {
      const SimCameraView* view = sim_view_of(frame);
      if (view == nullptr) return false;
      d = detector.detect_view(view->view, *view->world, spec.object,
                               ro.detector_seed + frame_index++);
    }
    consecutive = d && d->score >= mission.min_detection_score ? consecutive + 1 : 0;
    if (consecutive >= mission.confirm_detections) found.emplace(*d, frame.camera_pose);
    return found.has_value();
  };
  SimulatedRobot explorer_robot(scenario.world, scenario.start, ro);
  ExplorationController explorer(explorer_robot, {}, eo, callbacks);
  const SimulatedExplorationResult explored = run_exploration(explorer, explorer_robot);

  Outcome out;
  out.trajectory = explored.true_trajectory;
  out.path_length_m = explored.driven_m;
  out.sim_time_s = explored.robot_time_s;
  out.final_pose = explored.true_trajectory.back();
  out.mission.state = MissionState::kAborted;
  out.mission.failure = explored.stop == ExplorationStop::kMaxRobotTime ? MissionFailure::kTimeout
                                                                        : MissionFailure::kNotFound;
  if (!found) return out;

  // Approach the detection: the object point at the box centre's bearing and map range.
  const auto& [detection, estimated] = *found;
  const Pose2 approach = detection_approach(scenario.world.map, estimated, detection,
                                            CameraModel(ro.camera), options_.approach_distance_m);

  SimulatedRobotOptions after = ro;
  after.slam = false;  // The approach plans in the prior map, as the VLPG methods do.
  // The odometry restarts at the true pose; keep the estimate where exploration left it.
  after.estimate_offset = {estimated.x - out.final_pose.x, estimated.y - out.final_pose.y,
                           angle_difference(out.final_pose.theta, estimated.theta)};
  MissionOptions m = mission;
  m.max_duration_s = std::max(1e-3, mission.max_duration_s - explored.robot_time_s);
  SimulatedRobot robot(scenario.world, out.final_pose, after, frame_detector_);
  MissionController controller({nullptr, &world_.map, &encoder_}, robot, spec.object, m);
  controller.start_with_viewpoint(approach);
  drive(controller, robot, out.trajectory, out.path_length_m);
  out.mission = controller.result();
  out.mission.clusters_tried = 0;  // The approach viewpoint came from the detector, not the VLPG.
  out.sim_time_s += robot.now_s();
  out.final_pose = robot.true_pose();
  return out;
}

}  // namespace vlpg
