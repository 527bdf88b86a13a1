// Object centering with the real MPEPC local planner (paper Sec. IV-A): the robot sees an object
// at the edge of its image ~3 m away and the closed loop, re-detecting the object every cycle,
// must turn it to the image centre and approach it to d_thresh, then stop.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/camera_model.h"
#include "core/geometry/pose2.h"
#include "core/map/distance_field.h"
#include "core/map/occupancy_grid.h"
#include "core/planning/centering/bbox_depth.h"
#include "core/planning/centering/object_centering.h"
#include "core/planning/local/local_planner.h"
#include "core/planning/local/progress_to_goal.h"
#include "core/planning/unicycle.h"
#include "core/planning/unicycle_state.h"

namespace vlpg {
namespace {

constexpr double kCycleS = 0.1;              // Control period of the simulated loop, s.
constexpr int kMaxCycles = 300;              // The loop must settle within this many cycles.
constexpr double kCellM = 0.05;              // Resolution of the synthetic room, m.
constexpr double kCentredPx = 20.0;          // Largest horizontal pixel error that is centred.
constexpr double kStoppedMps = 0.05;         // Below this speed the robot has stopped.
constexpr double kDistanceToleranceM = 0.2;  // Final distance to the object within d_thresh +-.
constexpr int kSettledCycles = 10;  // ... and have stayed settled for this many at the end.

// An axis-aligned box of occupied cells, world frame, m.
struct Box {
  Eigen::Vector2d min;
  Eigen::Vector2d max;

  Eigen::Vector2d centre() const { return 0.5 * (min + max); }
  // Distance from 'p' to the nearest point of the box, m (0 inside).
  double distance_to(const Eigen::Vector2d& p) const {
    return (p.cwiseMax(min).cwiseMin(max) - p).norm();
  }
};

void fill(OccupancyGrid& grid, const Box& box) {
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Eigen::Vector2d c = grid.cell_center({x, y});
      if ((c.array() > box.min.array()).all() && (c.array() < box.max.array()).all()) {
        grid.set_value({x, y}, OccupancyGrid::kOccupied);
      }
    }
  }
}

// An 8 m x 6 m walled room holding a 0.3 m object block at (6, 3) and a pillar off the way.
struct Room {
  Box object{{5.85, 2.85}, {6.15, 3.15}};
  Box pillar{{4.4, 4.6}, {4.7, 4.9}};
  OccupancyGrid grid = OccupancyGrid::filled(160, 120, kCellM, {}, OccupancyGrid::kFree);

  Room() {
    for (int x = 0; x < grid.width(); ++x) {
      grid.set_value({x, 0}, OccupancyGrid::kOccupied);
      grid.set_value({x, grid.height() - 1}, OccupancyGrid::kOccupied);
    }
    for (int y = 0; y < grid.height(); ++y) {
      grid.set_value({0, y}, OccupancyGrid::kOccupied);
      grid.set_value({grid.width() - 1, y}, OccupancyGrid::kOccupied);
    }
    fill(grid, object);
    fill(grid, pillar);
  }
};

// A bearing-only synthetic detection: the box centre column is the exact projection of the
// object centre, the range the occupancy-map raycast along its line of sight (bbox_depth).
struct Detection {
  double u_px = 0.0;
  double range_m = 0.0;
};

std::optional<Detection> detect(const Room& room, const Pose2& camera_pose,
                                const CameraModel& camera) {
  const Eigen::Vector2d to_object = room.object.centre() - camera_pose.translation();
  const double bearing =
      angle_difference(camera_pose.theta, std::atan2(to_object.y(), to_object.x()));
  const std::optional<double> u = camera.column_of_bearing(bearing);
  if (!u) return std::nullopt;
  const std::optional<double> range = bbox_range(room.grid, camera_pose, *u, camera);
  if (!range) return std::nullopt;
  return Detection{*u, *range};
}

// How the closed loop is configured.
struct CenteringSetup {
  ObjectCenteringOptions centering;
  ProgressToGoalOptions progress;
  // The progress goal: the viewpoint facing the object from d_thresh + 0.1 m (the paper's
  // pipeline) when true, else the robot's own pose each cycle (the viewpoint already reached).
  bool goal_at_viewpoint = true;
  // The viewpoint's heading is this far off the object's bearing (left positive), rad: the
  // localization or viewpoint-guess error that the centering term has to correct.
  double viewpoint_heading_error_rad = 0.0;
};

struct CenteringRun {
  UnicycleState state;
  double pixel_error_px = std::numeric_limits<double>::infinity();  // Last detection's |u - W/2|.
  double initial_pixel_error_px = 0.0;
  double object_distance_m = 0.0;  // From the robot to the object's surface at the end, m.
  double min_clearance_m = std::numeric_limits<double>::infinity();
  int settled_cycle = -1;  // From this cycle on centred, stopped and at d_thresh (-1: never).
};

LocalPlannerOptions deterministic_planner_options() {
  LocalPlannerOptions options;
  options.optimizer.time_budget_s = 1.0;  // Evaluations, not the wall clock, bound each cycle.
  return options;
}

// The viewpoint the global planner would be sent to: d_thresh + 0.1 m off the object's surface
// on the side of 'start', facing 'heading_error_rad' away from the object centre.
Pose2 viewpoint_facing(const Room& room, const Pose2& start, double d_thresh_m,
                       double heading_error_rad) {
  const Eigen::Vector2d centre = room.object.centre();
  const Eigen::Vector2d away = (start.translation() - centre).normalized();
  const double half_size_m = 0.5 * (room.object.max.x() - room.object.min.x());
  const Eigen::Vector2d at = centre + (d_thresh_m + 0.1 + half_size_m) * away;
  return {at.x(), at.y(), std::atan2(-away.y(), -away.x()) + heading_error_rad};
}

// Runs kMaxCycles cycles from rest at 'start': detect, plan with the centering term, execute.
CenteringRun run_centering(const Room& room, const Pose2& start, const CenteringSetup& setup) {
  const CameraModel camera(CameraOptions{});
  const DistanceField field(room.grid, {});
  LocalPlanner planner(deterministic_planner_options());
  ObjectCenteringTerm centering(setup.centering, camera);
  const std::vector<const ProgressTerm*> extra_terms{&centering};
  const Pose2 viewpoint =
      viewpoint_facing(room, start, setup.centering.d_thresh_m, setup.viewpoint_heading_error_rad);
  const double half_width_px = 0.5 * camera.options().image_width;

  CenteringRun run;
  run.state = {start, 0.0, 0.0};
  for (int cycle = 0; cycle < kMaxCycles; ++cycle) {
    const std::optional<Detection> seen = detect(room, run.state.pose, camera);
    if (seen) {
      centering.set_observation(run.state.pose, seen->u_px, seen->range_m);
      run.pixel_error_px = std::abs(seen->u_px - half_width_px);
    } else {
      centering.clear_observation();
      run.pixel_error_px = std::numeric_limits<double>::infinity();
    }
    if (cycle == 0) run.initial_pixel_error_px = run.pixel_error_px;
    run.object_distance_m = room.object.distance_to(run.state.pose.translation());
    const bool settled =
        run.pixel_error_px < kCentredPx && std::abs(run.state.v_mps) < kStoppedMps &&
        std::abs(run.object_distance_m - setup.centering.d_thresh_m) <= kDistanceToleranceM;
    if (!settled) {
      run.settled_cycle = -1;
    } else if (run.settled_cycle < 0) {
      run.settled_cycle = cycle;
    }
    const ProgressToGoal progress({setup.goal_at_viewpoint ? viewpoint : run.state.pose},
                                  setup.progress);
    const LocalPlannerResult plan = planner.plan(run.state, field, progress, extra_terms);
    run.state = step_unicycle(run.state, plan.command, kCycleS);
    run.min_clearance_m =
        std::min(run.min_clearance_m, field.interpolate(run.state.pose.translation()));
  }
  return run;
}

void expect_centred_and_stopped(const CenteringRun& run, const CenteringSetup& setup,
                                const std::string& label) {
  std::printf(
      "[ %s ] settled after %.1f s sim: pixel error %.1f px (from %.1f), distance to the object "
      "%.3f m (d_thresh %.2f), speed %.3f m/s, min clearance %.3f m, pose %.2f %.2f %.1f deg\n",
      label.c_str(), run.settled_cycle * kCycleS, run.pixel_error_px, run.initial_pixel_error_px,
      run.object_distance_m, setup.centering.d_thresh_m, run.state.v_mps, run.min_clearance_m,
      run.state.pose.x, run.state.pose.y, rad_to_deg(run.state.pose.theta));
  const double half_width_px = 0.5 * CameraOptions{}.image_width;
  EXPECT_GE(run.initial_pixel_error_px, 0.8 * half_width_px) << "the object must start at the edge";
  // Settled before the end and stayed so: centred, stopped and at d_thresh for the last cycles.
  EXPECT_GE(run.settled_cycle, 0);
  EXPECT_LE(run.settled_cycle, kMaxCycles - kSettledCycles);
  EXPECT_LT(run.pixel_error_px, kCentredPx);
  EXPECT_LT(std::abs(run.state.v_mps), kStoppedMps);
  EXPECT_NEAR(run.object_distance_m, setup.centering.d_thresh_m, kDistanceToleranceM);
  EXPECT_GE(run.min_clearance_m, UnicycleLimits{}.radius_m - 0.5 * kCellM);
}

// The robot 3 m from the object, turned 40 deg left of it ('sign' = +1: the object at the right
// image edge) or right of it ('sign' = -1: at the left edge).
Pose2 start_with_object_at_edge(double sign) { return {3.0, 3.0, sign * deg_to_rad(40.0)}; }

// The defaults of ObjectCenteringOptions (12, 16) were tuned here: with (1, 1) the robot stops
// with the object 40 px off centre at a viewpoint 10 deg off, and, at the reached viewpoint with
// the default progress weight, 2.8 m from the object and 40 px off.
CenteringSetup recommended_setup() { return {}; }

// The paper's pipeline (Sec. IV-A): J_progress leads to the viewpoint guess, whose heading is
// 10 deg off the object (a localization error), and the centering term turns the object to the
// image centre as the robot nears it.
TEST(CenteringIntegrationTest, NavigatesToAnInexactViewpointAndCentresTheObject) {
  const Room room;
  for (const double sign : {1.0, -1.0}) {
    for (const double error_sign : {1.0, -1.0}) {
      CenteringSetup setup = recommended_setup();
      setup.viewpoint_heading_error_rad = error_sign * deg_to_rad(10.0);
      const CenteringRun run = run_centering(room, start_with_object_at_edge(sign), setup);
      expect_centred_and_stopped(run, setup,
                                 std::string("viewpoint off ") + (error_sign > 0 ? "+" : "-") +
                                     "10 deg, object at the " + (sign > 0 ? "right" : "left") +
                                     " edge");
    }
  }
}

// Once at the viewpoint guess, J_progress towards the robot's own pose only charges for moving
// (weighted down, 0.03), and the centering term alone must centre the object and zoom in to
// d_thresh.
TEST(CenteringIntegrationTest, CentresAndZoomsInFromTheReachedViewpoint) {
  const Room room;
  CenteringSetup setup = recommended_setup();
  setup.goal_at_viewpoint = false;
  setup.progress.weight = 0.03;
  for (const double sign : {1.0, -1.0}) {
    const CenteringRun run = run_centering(room, start_with_object_at_edge(sign), setup);
    expect_centred_and_stopped(
        run, setup,
        std::string("own pose, object at the ") + (sign > 0 ? "right" : "left") + " edge");
  }
}

}  // namespace
}  // namespace vlpg
