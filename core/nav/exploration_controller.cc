#include "core/nav/exploration_controller.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/geometry/pose2_format.h"
#include "core/options/option_checks.h"

namespace vlpg {
namespace {

using WallClock = std::chrono::steady_clock;

constexpr double kTimeEpsilonS = 1e-9;
// Goals tried within one control cycle after one ended, before the robot waits a cycle.
constexpr int kGoalsPerCycle = 4;

GoalNavigatorOptions coverage_navigation(const ExplorationOptions& options) {
  GoalNavigatorOptions n = options.navigation;
  n.planning_margin_m = options.coverage.planning_margin_m;
  return n;
}

}  // namespace

ExplorationController::ExplorationController(Robot& robot, FrameEmbedding embed,
                                             const ExplorationOptions& options,
                                             ExplorationCallbacks callbacks)
    : robot_(robot),
      embed_(std::move(embed)),
      options_(validated(options)),
      callbacks_(std::move(callbacks)),
      navigator_(robot, options_.navigation),
      coverage_navigator_(robot, coverage_navigation(options_)),
      coverage_(options_.coverage) {}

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
    if (target_ ? target_seen() : !goal_frontier_remains()) {
      ++result_.goals_reached;  // Seen on the way: no need to stand there.
      drop_goal(false);
    }
  }
  if (!navigate(state)) {
    finish(ExplorationStop::kNoReachableFrontier,
           "no reachable frontier (" + std::to_string(frontiers_.size()) + " unreachable) and " +
               (options_.coverage.enabled ? "no unseen place with a viewpoint is left"
                                          : "camera coverage off"));
    return false;
  }
  return true;
}

bool ExplorationController::navigate(const UnicycleState& state) {
  for (int attempt = 0; attempt < kGoalsPerCycle; ++attempt) {
    if (!goal_ && !select_goal()) return false;
    GoalNavigator& navigator = target_ ? coverage_navigator_ : navigator_;
    const GoalNavigatorStep step = navigator.tick(state);
    if (step.status == GoalStatus::kActive) return true;
    if (step.status == GoalStatus::kReached) ++result_.goals_reached;
    if (target_) {
      end_coverage_goal(step.status == GoalStatus::kReached
                            ? "not visible from the viewpoint " + to_string(*goal_)
                            : "its viewpoint was not reached: " + navigator.failure_reason());
      drop_goal(false);
      continue;
    }
    // A goal reached with its frontier still there could not see past it: not again.
    drop_goal(step.status == GoalStatus::kFailed || goal_frontier_remains());
  }
  robot_.stop();
  return true;
}

bool ExplorationController::offer_node() {
  const bool hands_frame = !embed_ && callbacks_.on_frame;
  const bool wants_node = !hands_frame && callbacks_.on_node;
  if (!wants_node && !hands_frame && !callbacks_.stop_on_frame && !options_.coverage.enabled) {
    return false;
  }
  const std::optional<CameraFrame> frame = robot_.latest_frame();
  if (!frame || (last_frame_ && *last_frame_ == frame->sequence)) return false;
  last_frame_ = frame->sequence;
  if (options_.coverage.enabled) {
    coverage_.mark(robot_.occupancy(), robot_.occupancy_version(), frame->camera_pose,
                   robot_.now_s());
  }
  if (hands_frame) {
    ++result_.nodes_offered;
    callbacks_.on_frame(*frame);
  } else if (wants_node) {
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
  if (select_frontier_goal(costmap, *start)) return true;
  return options_.coverage.enabled && select_coverage_goal(costmap, *start);
}

bool ExplorationController::select_frontier_goal(const Costmap& costmap, CellIndex start) {
  frontiers_ = detect_frontiers(robot_.occupancy(), costmap, start, options_.frontier);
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

bool ExplorationController::select_coverage_goal(const Costmap& costmap, CellIndex start) {
  const std::vector<float> distances = reachable_distances(costmap, start);
  for (CoverageTarget& t : coverage_targets(robot_.occupancy(), costmap, distances, coverage_)) {
    if (!t.viewpoint) {
      give_up(t, "no reachable cell with clearance within " +
                     std::to_string(options_.coverage.view_distance_m) + " m sees it");
      continue;
    }
    if (!coverage_navigator_.start(*t.viewpoint, options_.coverage.heading_tolerance_rad)) {
      give_up(t, "its viewpoint is unreachable: " + coverage_navigator_.failure_reason());
      continue;
    }
    goal_ = *t.viewpoint;
    target_ = std::move(t);
    ++result_.coverage_goals;
    return true;
  }
  return false;
}

void ExplorationController::end_coverage_goal(const std::string& why) {
  give_up(*target_, why);
  target_.reset();
}

void ExplorationController::give_up(const CoverageTarget& target, const std::string& reason) {
  std::int64_t unseen = 0;
  for (const std::int32_t i : target.cells) unseen += coverage_.seen(i) ? 0 : 1;
  coverage_.give_up(target.cells);
  if (unseen == 0) return;
  result_.given_up.push_back(
      {target.aim, static_cast<double>(unseen) * robot_.occupancy().cell_area(), reason});
}

void ExplorationController::drop_goal(bool blacklist) {
  if (blacklist && goal_) {
    blacklist_.push_back(goal_->translation());
    ++result_.goals_abandoned;
  }
  goal_.reset();
  target_.reset();
  navigator_.clear();
  coverage_navigator_.clear();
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

bool ExplorationController::target_seen() const {
  return std::all_of(target_->cells.begin(), target_->cells.end(),
                     [this](std::int32_t i) { return coverage_.seen(i); });
}

bool ExplorationController::is_blacklisted(const Eigen::Vector2d& p) const {
  return std::any_of(blacklist_.begin(), blacklist_.end(), [&](const Eigen::Vector2d& b) {
    return (b - p).norm() < options_.blacklist_radius_m;
  });
}

void ExplorationController::mark_seen(const Pose2& camera_pose) {
  coverage_.mark(robot_.occupancy(), robot_.occupancy_version(), camera_pose, robot_.now_s());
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
  result_.seen_fraction = seen_fraction(&result_.reachable_free_cells);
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

double ExplorationController::seen_fraction(std::int64_t* reachable) const {
  const OccupancyGrid& map = robot_.occupancy();
  const std::optional<CellIndex> robot = map.world_to_cell(robot_.state().pose.translation());
  const std::vector<std::int32_t> cells =
      robot ? connected_free_cells(map, *robot) : std::vector<std::int32_t>{};
  if (reachable != nullptr) *reachable = static_cast<std::int64_t>(cells.size());
  if (cells.empty()) return 0.0;
  const auto seen = std::count_if(cells.begin(), cells.end(),
                                  [this](std::int32_t i) { return coverage_.seen(i); });
  return static_cast<double>(seen) / static_cast<double>(cells.size());
}

ExplorationProgress ExplorationController::progress() const {
  ExplorationProgress p;
  p.explored_m2 = free_area_m2();
  p.nodes = result_.nodes_inserted;
  p.frontiers = static_cast<std::int64_t>(frontiers_.size());
  p.seen_fraction = seen_fraction(nullptr);
  p.robot_time_s = started_ ? robot_.now_s() - start_s_ : 0.0;
  p.wall_s = std::chrono::duration<double>(WallClock::now() - wall_start_).count();
  return p;
}

}  // namespace vlpg
