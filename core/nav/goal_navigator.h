#ifndef VLPG_CORE_NAV_GOAL_NAVIGATOR_H_
#define VLPG_CORE_NAV_GOAL_NAVIGATOR_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/map/distance_field.h"
#include "core/nav/goal_navigator_options.h"
#include "core/nav/robot.h"
#include "core/planning/costmap.h"
#include "core/planning/local/waypoint_follower.h"

namespace vlpg {

enum class GoalStatus { kIdle, kActive, kReached, kFailed };

// Why a goal failed.
enum class GoalFailure {
  kNone,
  kNoPath,      // Theta* found none (or no free cell near the robot or the goal).
  kStuck,       // No progress to the goal position after every replan.
  kCannotTurn,  // At the goal position, the heading did not come round.
  kRobotFailed  // A goal_pose robot's own navigation reported failure.
};

// What one tick() did.
struct GoalNavigatorStep {
  GoalStatus status = GoalStatus::kIdle;
  bool stuck_replanned = false;  // No progress: a new path was planned this cycle.
};

// Drives a Robot to one goal pose at a time, for missions and exploration alike. cmd_vel robots:
// the robot's map as a costmap (rebuilt when its version changes), Theta* from the nearest free
// cell with the planning margin, the MPEPC waypoint follower behind the rotation shim, periodic
// replans, and replans when stuck. A goal is reached only within the follower's position AND
// heading tolerances: at the position the robot turns in place to the heading (Nav2's
// RotationShimController rotate_to_heading), and that turn counts as progress, so it is never
// taken for being stuck. goal_pose robots get the goal through navigate_to() and report it.
// Driven by tick() once per control period from the controller's thread.
class GoalNavigator {
 public:
  // Keeps a reference to 'robot'. Throws std::invalid_argument for bad 'options'.
  GoalNavigator(Robot& robot, const GoalNavigatorOptions& options);

  // Drives to 'goal' from now on (replacing any goal). Returns false, with failure() and
  // failure_reason() set, when no path was found; the robot is not commanded then.
  bool start(const Pose2& goal);
  // As above, reached only within 'heading_tolerance_rad' (rad, > 0) of the goal's heading
  // instead of the follower's tolerance, e.g. a viewpoint that must face what it looks at.
  bool start(const Pose2& goal, double heading_tolerance_rad);
  // One control cycle towards the goal from 'state' (the robot's): commands the robot while
  // active. Once reached or failed the robot is left to the caller.
  GoalNavigatorStep tick(const UnicycleState& state);
  // Forgets the goal (status kIdle); does not command the robot.
  void clear();

  GoalStatus status() const { return status_; }
  const std::optional<Pose2>& goal() const { return goal_; }
  const std::vector<Pose2>& path() const { return path_; }  // The last path planned.
  GoalFailure failure() const { return failure_; }
  const std::string& failure_reason() const { return reason_; }
  bool turning() const { return turning_; }  // In the final in-place turn.

  // Rebuilds the costmap when the robot's map changed: at once with 'force', else at most every
  // map_update_period_s. The costmap and field below are valid after the first call.
  void refresh_maps(bool force);
  const Costmap& costmap() const { return *costmap_; }
  const DistanceField& field() const { return *field_; }
  // 'pose' when its costmap cell is not lethal, else the nearest cell within
  // start_search_radius_m that is not (heading kept); nullopt when none is.
  std::optional<Pose2> nearest_free(const Pose2& pose) const;
  const GoalNavigatorOptions& options() const { return options_; }

 private:
  bool plan_path(const Pose2& robot);
  GoalNavigatorStep tick_cmd_vel(const UnicycleState& state);
  GoalNavigatorStep tick_goal_pose();
  GoalNavigatorStep final_turn(double heading_error);
  bool note_progress(const UnicycleState& state, double heading_error);
  double distance_to_goal(const Pose2& pose) const;
  GoalNavigatorStep fail(GoalFailure failure, const std::string& reason);

  Robot& robot_;
  GoalNavigatorOptions options_;
  std::uint64_t map_version_ = 0;
  double last_refresh_s_ = 0.0;
  std::optional<DistanceField> field_;
  std::optional<Costmap> costmap_;

  GoalStatus status_ = GoalStatus::kIdle;
  GoalFailure failure_ = GoalFailure::kNone;
  std::string reason_;
  std::optional<Pose2> goal_;
  std::vector<Pose2> path_;
  std::optional<WaypointFollower> follower_;
  double next_replan_s_ = 0.0;
  double best_distance_m_ = 0.0;  // The least distance_to_goal() since the last progress.
  Eigen::Vector2d progress_position_ = Eigen::Vector2d::Zero();  // Where that was, map frame.
  double best_heading_error_rad_ = 0.0;
  double progress_time_s_ = 0.0;
  int stuck_replans_ = 0;
  bool turning_ = false;
  double heading_tolerance_rad_ = 0.0;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_GOAL_NAVIGATOR_H_
