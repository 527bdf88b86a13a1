#ifndef VLPG_CORE_SIM_SIMULATED_ROBOT_H_
#define VLPG_CORE_SIM_SIMULATED_ROBOT_H_

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string_view>

#include "core/geometry/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/nav/robot.h"
#include "core/perception/detector.h"
#include "core/planning/unicycle_limits.h"
#include "core/sim/column_camera.h"
#include "core/sim/exploration_map.h"
#include "core/sim/sim_clock.h"
#include "core/sim/sim_detector.h"
#include "core/sim/sim_robot.h"
#include "core/sim/sim_robot_options.h"
#include "core/sim/world.h"

namespace vlpg {

struct SimulatedRobotOptions {
  UnicycleLimits limits;        // Kinematics and footprint.
  SimRobotOptions robot;        // Control period and odometry noise.
  CameraOptions camera;         // The camera whose frames the detector sees.
  SimDetectorOptions detector;  // The simulated open-vocabulary detector.
  // A localization bias, as a map-based localizer (AMCL) with a wrong fit holds it: the
  // estimate is the odometry plus (dx, dy, dtheta) in the map frame, component-wise. 0: none.
  Pose2 estimate_offset;
  std::uint64_t detector_seed = 11;  // Frame k is detected with seed detector_seed + k.
  // latest_frame() paints the BGR image; off, its frames carry the privileged view only (all the
  // simulated encoder and detector read), which spares the painting in evaluation.
  bool frame_pixels = true;
  // The robot maps with its 360-degree range sensor (ExplorationMap, the simulated SLAM):
  // occupancy() starts unknown and grows as it drives, so it has frontiers like a real robot.
  // Off, occupancy() is the true map (a prior map, as missions in evaluation use).
  bool slam = false;
  double slam_range_m = 4.0;  // The mapping sensor's range (a lidar's), m, > 0.

  // Throws std::invalid_argument naming the first field (or nested field) out of range.
  void validate() const;
};

// The in-process simulated robot behind the Robot interface: the unicycle of SimRobot in a
// World whose true map (or, with slam, the map its range sensor built) is the map it navigates
// in, its column camera and the simulated detector (or, when given one, a detector of the painted
// frames, e.g. CLIP's). Velocity commands only (capability cmd_vel); step() advances it by one
// control period with the last command. Owns its World, so perturbed copies can be handed in.
class SimulatedRobot final : public Robot {
 public:
  // Throws std::invalid_argument for bad options or a 'start' in collision. A 'frame_detector'
  // detects in the painted frames instead of the simulated detector in the camera views.
  SimulatedRobot(World world, const Pose2& start, const SimulatedRobotOptions& options,
                 std::shared_ptr<const Detector> frame_detector = nullptr);

  RobotCapabilities capabilities() const override { return {false, true}; }
  double now_s() const override { return clock_.now_s(); }
  UnicycleState state() const override;
  const OccupancyGrid& occupancy() const override;
  // Increases whenever the SLAM map gains cells; 1 for the true map.
  std::uint64_t occupancy_version() const override { return map_version_; }
  RobotObservation observe(std::string_view object_phrase) override;
  // The frame of the current control period (sequence: its tick), from the true pose, with its
  // SimCameraView as the privileged view; the camera pose is the estimated pose.
  std::optional<CameraFrame> latest_frame() const override;
  void command_velocity(const UnicycleCommand& command) override { command_ = command; }
  // Throws std::logic_error: the simulated robot has no navigation stack of its own.
  void navigate_to(const Pose2& goal) override;
  NavigationStatus navigation_status() const override { return NavigationStatus::kIdle; }
  void stop() override { command_ = {}; }

  // Executes the last command for one control period.
  SimRobotStep step();
  const Pose2& true_pose() const { return robot_.pose(); }
  const World& world() const { return *world_; }
  const ColumnCamera& camera() const { return *camera_; }
  // The camera view from the true pose, and the frame painted from it.
  CameraView view() const { return camera_->render_view(robot_.pose()); }
  cv::Mat render_frame() const;
  std::int64_t collisions() const { return robot_.collisions(); }
  double control_period_s() const { return clock_.period_s(); }

 private:
  SimulatedRobotOptions options_;
  std::shared_ptr<const World> world_;  // On the heap: the camera and frames keep it.
  std::unique_ptr<const ColumnCamera> camera_;
  SimDetector detector_;
  std::shared_ptr<const Detector> frame_detector_;
  SimRobot robot_;
  SimClock clock_;
  std::optional<ExplorationMap> slam_;  // With options.slam only.
  std::uint64_t map_version_ = 1;
  UnicycleCommand command_;
  std::uint64_t frames_ = 0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_SIM_SIMULATED_ROBOT_H_
