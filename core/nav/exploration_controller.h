#ifndef VLPG_CORE_NAV_EXPLORATION_CONTROLLER_H_
#define VLPG_CORE_NAV_EXPLORATION_CONTROLLER_H_

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/nav/camera_coverage.h"
#include "core/nav/exploration_callbacks.h"
#include "core/nav/exploration_options.h"
#include "core/nav/exploration_progress.h"
#include "core/nav/exploration_result.h"
#include "core/nav/frontier.h"
#include "core/nav/goal_navigator.h"
#include "core/nav/robot.h"
#include "core/perception/frame_embedding.h"

namespace vlpg {

// Frontier exploration over any Robot that builds the VLPG (paper Sec. III-A; Yamauchi, CIRA
// 1997): frontiers of the robot's own map (Robot::occupancy()), the nearest reachable one's goal
// driven to through GoalNavigator, moved on from when the frontier is seen, its goal reached, or
// the goal is unreachable or stuck (then given up, i.e. blacklisted). Then camera coverage: a
// map of the free cells the camera has seen (CameraCoverage), and viewpoints facing the unseen
// patches, until none is left; what stays unseen is given up with a reason. Every node period the
// robot's latest frame is embedded by 'embed' and offered to callbacks.on_node at the frame's
// camera pose (eq. 2's novelty test is the caller's), or, with no 'embed', handed as it is to
// callbacks.on_frame. Driven by tick() once per control period
// from one thread; the caller advances the robot between ticks.
class ExplorationController {
 public:
  // Keeps a reference to 'robot'. Throws std::invalid_argument for bad 'options'.
  ExplorationController(Robot& robot, FrameEmbedding embed, const ExplorationOptions& options,
                        ExplorationCallbacks callbacks = {});

  // One control cycle: offer a node when due, pick or follow a goal, command the robot.
  // Returns false once exploration has ended (then result() is complete).
  bool tick();
  // Stops the robot and ends exploration (kCanceled) with 'reason'; no-op once ended.
  void cancel(const std::string& reason);
  // Marks what a camera at 'camera_pose' saw of the robot's current map as seen, so camera
  // coverage looks elsewhere (views taken before, e.g. a VLPG's nodes). A later map of another
  // size or origin forgets it, as it forgets what the robot saw.
  void mark_seen(const Pose2& camera_pose);

  bool done() const { return done_; }
  ExplorationProgress progress() const;
  const ExplorationResult& result() const { return result_; }
  const std::vector<Frontier>& frontiers() const { return frontiers_; }
  const GoalNavigator& navigator() const { return navigator_; }
  // The goal driven to (a frontier's or a coverage viewpoint), and the path planned to it.
  const std::optional<Pose2>& goal() const { return goal_; }
  const std::vector<Pose2>& path() const {
    return target_ ? coverage_navigator_.path() : navigator_.path();
  }

 private:
  bool offer_node();
  bool select_goal();
  bool select_frontier_goal(const Costmap& costmap, CellIndex start);
  bool select_coverage_goal(const Costmap& costmap, CellIndex start);
  void end_coverage_goal(const std::string& why);
  void give_up(const CoverageTarget& target, const std::string& reason);
  double seen_fraction(std::int64_t* reachable) const;
  void drop_goal(bool blacklist);
  bool goal_frontier_remains() const;
  bool target_seen() const;  // Every cell of the coverage goal's patch was seen.
  bool is_blacklisted(const Eigen::Vector2d& p) const;
  bool navigate(const UnicycleState& state);
  void finish(ExplorationStop stop, const std::string& reason);
  double free_area_m2() const;

  Robot& robot_;
  FrameEmbedding embed_;
  ExplorationOptions options_;
  ExplorationCallbacks callbacks_;
  GoalNavigator navigator_;
  // Coverage viewpoints are driven to with the missions' planning margin: the follower stalled
  // in gaps that frontier goals, planned without it, take.
  GoalNavigator coverage_navigator_;
  CameraCoverage coverage_;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();

  bool started_ = false;
  bool done_ = false;
  double start_s_ = 0.0;
  double next_node_s_ = 0.0;
  double next_progress_s_ = 0.0;
  double next_goal_check_s_ = 0.0;
  std::optional<std::uint64_t> last_frame_;  // Sequence of the last frame offered.
  std::optional<Pose2> goal_;
  std::optional<CoverageTarget> target_;  // The patch a coverage goal looks at.
  std::vector<Eigen::Vector2d> blacklist_;
  std::vector<Frontier> frontiers_;
  ExplorationResult result_;
};

}  // namespace vlpg

#endif  // VLPG_CORE_NAV_EXPLORATION_CONTROLLER_H_
