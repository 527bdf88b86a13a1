#include "core/nav/exploration_controller.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/options/option_checks.h"

namespace vlpg {
namespace {

using WallClock = std::chrono::steady_clock;

constexpr double kTimeEpsilonS = 1e-9;
// Goals tried within one control cycle after one ended, before the robot waits a cycle.
constexpr int kGoalsPerCycle = 4;

}  // namespace

ExplorationController::ExplorationController(Robot& robot, FrameEmbedding embed,
                                             const ExplorationOptions& options,
                                             ExplorationCallbacks callbacks)
    : robot_(robot),
      embed_(std::move(embed)),
      options_(validated(options)),
      callbacks_(std::move(callbacks)),
      navigator_(robot, options_.navigation) {}

bool ExplorationController::tick() {
  if (done_) return false;
  const double now = robot_.now_s();
  if (!started_) {
    started_ = true;
    start_s_ = now;
    next_node_s_ = now;
    next_progress_s_ = now;
    next_goal_check_s_ = now + options_.navigation.replan_period_s;
  }
  const UnicycleState state = robot_.state();
  result_.trajectory.push_back(state.pose);
  if (now - start_s_ >= options_.max_robot_time_s) {
    finish(ExplorationStop::kMaxRobotTime,
           "the time limit of " + std::to_string(std::lround(options_.max_robot_time_s)) +
               " s ran out");
    return false;
  }
  if (now + kTimeEpsilonS >= next_node_s_) {
    next_node_s_ += options_.node_period_s;
    if (offer_node()) {
      finish(ExplorationStop::kStoppedByView, "stopped by what the camera saw");
      return false;
    }
  }
  if (now + kTimeEpsilonS >= next_progress_s_) {
    if (callbacks_.on_progress) callbacks_.on_progress(progress());
    next_progress_s_ += options_.progress_period_s;
  }
  navigator_.refresh_maps(false);
  if (goal_ && now >= next_goal_check_s_) {
    next_goal_check_s_ = now + options_.navigation.replan_period_s;
    if (!goal_frontier_remains()) {
      ++result_.goals_reached;  // Seen on the way: no need to stand there.
      drop_goal(false);
    }
  }
  if (!navigate(state)) {
    finish(ExplorationStop::kNoReachableFrontier,
           "no reachable frontier is left (" + std::to_string(frontiers_.size()) + " remain)");
    return false;
  }
  return true;
}

bool ExplorationController::navigate(const UnicycleState& state) {
  for (int attempt = 0; attempt < kGoalsPerCycle; ++attempt) {
    if (!goal_ && !select_goal()) return false;
    const GoalNavigatorStep step = navigator_.tick(state);
    if (step.status == GoalStatus::kActive) return true;
    if (step.status == GoalStatus::kReached) ++result_.goals_reached;
    // A goal reached with its frontier still there could not see past it: not again.
    drop_goal(step.status == GoalStatus::kFailed || goal_frontier_remains());
  }
  robot_.stop();
  return true;
}

bool ExplorationController::offer_node() {
  const bool wants_node = static_cast<bool>(callbacks_.on_node);
  if (!wants_node && !callbacks_.stop_on_frame) return false;
  const std::optional<CameraFrame> frame = robot_.latest_frame();
  if (!frame || (last_frame_ && *last_frame_ == frame->sequence)) return false;
  last_frame_ = frame->sequence;
  if (wants_node) {
    const std::optional<std::vector<float>> embedding = embed_ ? embed_(*frame) : std::nullopt;
    if (embedding) {
      ++result_.nodes_offered;
      if (callbacks_.on_node({frame->stamp_s, frame->camera_pose, *embedding})) {
        ++result_.nodes_inserted;
      }
    }
  }
  return callbacks_.stop_on_frame && callbacks_.stop_on_frame(*frame);
}

bool ExplorationController::select_goal() {
  navigator_.refresh_maps(true);
  const Costmap& costmap = navigator_.costmap();
  const std::optional<Pose2> from = navigator_.nearest_free(robot_.state().pose);
  const std::optional<CellIndex> start =
      from ? costmap.world_to_cell(from->translation()) : std::nullopt;
  if (!start) return false;
  frontiers_ = detect_frontiers(robot_.occupancy(), costmap, *start, options_.frontier);
  std::sort(frontiers_.begin(), frontiers_.end(), [](const Frontier& a, const Frontier& b) {
    return a.goal_distance_m < b.goal_distance_m;
  });
  for (const Frontier& f : frontiers_) {
    if (!f.goal) break;  // Sorted: the rest are unreachable too.
    const Eigen::Vector2d p = costmap.cell_center(*f.goal);
    if (is_blacklisted(p)) continue;
    const Eigen::Vector2d look = f.centroid - p;
    const double heading = look.norm() > 0.0 ? std::atan2(look.y(), look.x()) : 0.0;
    if (navigator_.start({p.x(), p.y(), heading})) {
      goal_ = Pose2{p.x(), p.y(), heading};
      next_goal_check_s_ = robot_.now_s() + options_.navigation.replan_period_s;
      return true;
    }
    blacklist_.push_back(p);
    ++result_.goals_abandoned;
  }
  return false;
}

void ExplorationController::drop_goal(bool blacklist) {
  if (blacklist && goal_) {
    blacklist_.push_back(goal_->translation());
    ++result_.goals_abandoned;
  }
  goal_.reset();
  navigator_.clear();
}

bool ExplorationController::goal_frontier_remains() const {
  if (!goal_) return false;
  const OccupancyGrid& known = robot_.occupancy();
  const std::optional<CellIndex> g = known.world_to_cell(goal_->translation());
  if (!g) return false;
  const int radius =
      static_cast<int>(std::ceil(options_.frontier.goal_search_radius_m / known.resolution())) + 1;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const CellIndex c{g->x + dx, g->y + dy};
      if (dx * dx + dy * dy <= radius * radius && known.in_bounds(c) &&
          is_frontier_cell(known, c)) {
        return true;
      }
    }
  }
  return false;
}

bool ExplorationController::is_blacklisted(const Eigen::Vector2d& p) const {
  return std::any_of(blacklist_.begin(), blacklist_.end(), [&](const Eigen::Vector2d& b) {
    return (b - p).norm() < options_.blacklist_radius_m;
  });
}

void ExplorationController::cancel(const std::string& reason) {
  if (done_) return;
  finish(ExplorationStop::kCanceled, reason);
}

void ExplorationController::finish(ExplorationStop stop, const std::string& reason) {
  robot_.stop();
  done_ = true;
  result_.stop = stop;
  result_.reason = reason;
  result_.known_map = robot_.occupancy();
  result_.explored_m2 = free_area_m2();
  result_.robot_time_s = robot_.now_s() - start_s_;
  result_.frontiers_left = static_cast<std::int64_t>(frontiers_.size());
  result_.wall_s = std::chrono::duration<double>(WallClock::now() - wall_start_).count();
  if (callbacks_.on_progress) callbacks_.on_progress(progress());
}

double ExplorationController::free_area_m2() const {
  const OccupancyGrid& map = robot_.occupancy();
  const std::int64_t free = std::count_if(map.data().begin(), map.data().end(), [](std::int8_t v) {
    return v >= 0 && v < OccupancyGrid::kOccupiedThreshold;
  });
  return static_cast<double>(free) * map.cell_area();
}

ExplorationProgress ExplorationController::progress() const {
  ExplorationProgress p;
  p.explored_m2 = free_area_m2();
  p.nodes = result_.nodes_inserted;
  p.frontiers = static_cast<std::int64_t>(frontiers_.size());
  p.robot_time_s = started_ ? robot_.now_s() - start_s_ : 0.0;
  p.wall_s = std::chrono::duration<double>(WallClock::now() - wall_start_).count();
  return p;
}

}  // namespace vlpg
