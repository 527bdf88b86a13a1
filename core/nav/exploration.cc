#include "core/nav/exploration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/geometry/angle.h"
#include "core/map/distance_field.h"
#include "core/nav/exploration_map.h"
#include "core/nav/frontier.h"
#include "core/nav/rotation_shim.h"
#include "core/options/option_checks.h"
#include "core/planning/costmap.h"
#include "core/planning/global/planner_error.h"
#include "core/planning/global/theta_star.h"
#include "core/planning/local/waypoint_follower.h"
#include "core/sim/column_camera.h"
#include "core/sim/frame_renderer.h"
#include "core/sim/sim_clock.h"
#include "core/sim/sim_encoder.h"
#include "core/sim/sim_robot.h"

namespace vlpg {
namespace {

using WallClock = std::chrono::steady_clock;

constexpr double kStuckProgressM = 0.25;     // A goal this much closer resets the stuck timer, m.
constexpr double kStartSearchRadiusM = 0.5;  // A lethal robot cell plans from a free one this near.
constexpr double kTimeEpsilonS = 1e-9;

// One exploration run; run() is called once.
class Explorer {
 public:
  Explorer(const World& world, const Pose2& start, const Encoder& encoder,
           const ExplorationOptions& options, const ExplorationCallbacks& callbacks)
      : world_(world),
        encoder_(encoder),
        sim_encoder_(dynamic_cast<const SimEncoder*>(&encoder)),
        options_(validated(options)),
        callbacks_(callbacks),
        robot_(world.map, options.limits, options.robot, start),
        clock_(options.robot.control_period_s),
        map_(world.map, options.sensor_range_m),
        camera_(world, options.camera) {}

  ExplorationResult run();

 private:
  void observe();
  void refresh_maps(bool force);
  void offer_node();
  bool view_says_stop();
  bool select_goal();
  bool plan_to(const Pose2& goal);
  void drop_goal(bool blacklist);
  void rotate_towards_path(WaypointFollowerStep& step) const;
  bool goal_frontier_remains() const;
  bool is_blacklisted(const Eigen::Vector2d& p) const;
  std::optional<CellIndex> planning_start() const;
  void report_progress();

  const World& world_;
  const Encoder& encoder_;
  const SimEncoder* sim_encoder_;  // 'encoder_' when it embeds views rather than frames.
  const ExplorationOptions& options_;
  const ExplorationCallbacks& callbacks_;
  SimRobot robot_;
  SimClock clock_;
  ExplorationMap map_;
  ColumnCamera camera_;
  WallClock::time_point wall_start_ = WallClock::now();

  bool map_dirty_ = true;
  double last_refresh_s_ = -std::numeric_limits<double>::infinity();
  std::optional<DistanceField> field_;
  std::optional<Costmap> costmap_;

  std::optional<Pose2> goal_;
  std::optional<WaypointFollower> follower_;
  double next_replan_s_ = 0.0;
  double best_goal_distance_m_ = 0.0;
  double best_goal_time_s_ = 0.0;
  std::vector<Eigen::Vector2d> blacklist_;
  std::int64_t frontiers_ = 0;
  ExplorationResult result_;
};

ExplorationResult Explorer::run() {
  observe();
  result_.trajectory.push_back(robot_.pose());
  result_.estimated_trajectory.push_back(robot_.estimated_pose());
  double next_node_s = 0.0;
  double next_progress_s = 0.0;
  while (true) {
    const double now = clock_.now_s();
    if (now >= options_.max_sim_time_s) {
      result_.stop = ExplorationStop::kMaxSimTime;
      break;
    }
    if (now + kTimeEpsilonS >= next_node_s) {
      offer_node();
      next_node_s += options_.node_period_s;
      if (view_says_stop()) {
        result_.stop = ExplorationStop::kStoppedByView;
        break;
      }
    }
    if (now + kTimeEpsilonS >= next_progress_s) {
      report_progress();
      next_progress_s += options_.progress_period_s;
    }
    refresh_maps(false);
    if (goal_ && now >= next_replan_s_) {
      if (!goal_frontier_remains()) {
        ++result_.goals_reached;
        drop_goal(false);
      } else {
        refresh_maps(true);
        if (!plan_to(*goal_)) drop_goal(true);
      }
    }
    if (!goal_ && !select_goal()) {
      result_.stop = ExplorationStop::kNoReachableFrontier;
      break;
    }
    WaypointFollowerStep step = follower_->step(robot_.state(), *field_);
    if (step.goal_reached) {
      ++result_.goals_reached;
      drop_goal(goal_frontier_remains());
      continue;
    }
    rotate_towards_path(step);
    const double to_goal = distance(robot_.pose(), *goal_);
    if (to_goal < best_goal_distance_m_ - kStuckProgressM) {
      best_goal_distance_m_ = to_goal;
      best_goal_time_s_ = now;
    } else if (now - best_goal_time_s_ > options_.stuck_timeout_s) {
      drop_goal(true);
      continue;
    }
    const Pose2 before = robot_.pose();
    robot_.step(step.command);
    clock_.advance();
    observe();
    result_.driven_m += distance(before, robot_.pose());
    result_.trajectory.push_back(robot_.pose());
    result_.estimated_trajectory.push_back(robot_.estimated_pose());
  }
  result_.sim_time_s = clock_.now_s();
  result_.collisions = robot_.collisions();
  result_.explored_m2 = map_.free_area_m2();
  result_.known_map = map_.known();
  report_progress();
  result_.wall_s = std::chrono::duration<double>(WallClock::now() - wall_start_).count();
  return result_;
}

void Explorer::observe() {
  if (map_.observe(robot_.pose()) > 0) map_dirty_ = true;
}

void Explorer::refresh_maps(bool force) {
  const double now = clock_.now_s();
  if (field_ && !(map_dirty_ && (force || now - last_refresh_s_ >= options_.map_update_period_s))) {
    return;
  }
  DistanceFieldOptions field_options;
  field_options.unknown_is_obstacle = true;
  field_.emplace(map_.known(), field_options);
  CostmapOptions costmap_options = options_.costmap;
  costmap_options.robot_radius_m = options_.limits.radius_m;
  costmap_.emplace(map_.known(), *field_, costmap_options);
  map_dirty_ = false;
  last_refresh_s_ = now;
}

void Explorer::offer_node() {
  const auto offered = static_cast<std::uint64_t>(result_.nodes_offered++);
  if (!callbacks_.on_node) return;  // Nobody keeps nodes (a baseline's search): skip the encoder.
  std::vector<float> embedding;
  if (sim_encoder_ != nullptr) {
    embedding = sim_encoder_->encode_view(camera_.render_view(robot_.pose()), world_,
                                          options_.encoder_seed + offered);
  } else {
    std::vector<ColumnSpan> spans;
    const CameraView view = camera_.render_view(robot_.pose(), spans);
    embedding = encoder_.encode_image(render_frame(view, spans, world_));
  }
  const NodeInput input{clock_.now_s(), robot_.estimated_pose(), embedding};
  if (callbacks_.on_node(input)) ++result_.nodes_inserted;
}

bool Explorer::view_says_stop() {
  if (!callbacks_.stop_on_view) return false;
  return callbacks_.stop_on_view(camera_.render_view(robot_.pose()), robot_.estimated_pose());
}

std::optional<CellIndex> Explorer::planning_start() const {
  const std::optional<CellIndex> cell = costmap_->world_to_cell(robot_.pose().translation());
  if (!cell) return std::nullopt;
  return nearest_free_cell(*costmap_, *cell, kStartSearchRadiusM);
}

bool Explorer::select_goal() {
  refresh_maps(true);
  const std::optional<CellIndex> start = planning_start();
  if (!start) return false;
  std::vector<Frontier> frontiers =
      detect_frontiers(map_.known(), *costmap_, *start, options_.frontier);
  frontiers_ = static_cast<std::int64_t>(frontiers.size());
  std::sort(frontiers.begin(), frontiers.end(), [](const Frontier& a, const Frontier& b) {
    return a.goal_distance_m < b.goal_distance_m;
  });
  for (const Frontier& f : frontiers) {
    if (!f.goal) break;  // Sorted: the rest are unreachable too.
    const Eigen::Vector2d p = costmap_->cell_center(*f.goal);
    if (is_blacklisted(p)) continue;
    const Eigen::Vector2d look = f.centroid - p;
    const double heading = look.norm() > 0.0 ? std::atan2(look.y(), look.x()) : 0.0;
    if (plan_to({p.x(), p.y(), heading})) return true;
    blacklist_.push_back(p);
    ++result_.goals_abandoned;
  }
  return false;
}

bool Explorer::plan_to(const Pose2& goal) {
  const std::optional<CellIndex> start = planning_start();
  if (!start) return false;
  const Eigen::Vector2d s = costmap_->cell_center(*start);
  const bool moved = !(*start == *costmap_->world_to_cell(robot_.pose().translation()));
  const Pose2 from = moved ? Pose2{s.x(), s.y(), robot_.pose().theta} : robot_.pose();
  try {
    ThetaStar planner(*costmap_, options_.search);
    Path path = planner.plan(from, goal);
    if (moved) path.waypoints.front() = robot_.pose();
    const bool new_goal = !goal_ || !(*goal_ == goal);
    follower_.emplace(std::move(path.waypoints), options_.follower);
    if (new_goal) {
      goal_ = goal;
      best_goal_distance_m_ = distance(robot_.pose(), goal);
      best_goal_time_s_ = clock_.now_s();
    }
    next_replan_s_ = clock_.now_s() + options_.replan_period_s;
    return true;
  } catch (const PlannerError&) {
    return false;
  }
}

void Explorer::rotate_towards_path(WaypointFollowerStep& step) const {
  RotationShimOptions shim;
  shim.rotate_in_place_rad = options_.rotate_in_place_rad;
  shim.rotate_gain_per_s = options_.rotate_gain_per_s;
  shim.max_turn_radps = options_.limits.w_max_radps;
  shim.min_distance_m = options_.follower.goal_tolerance_m;
  step.command = rotate_towards(robot_.pose(), follower_->progress().lookahead().translation(),
                                step.command, shim);
}

void Explorer::drop_goal(bool blacklist) {
  if (blacklist && goal_) {
    blacklist_.push_back(goal_->translation());
    ++result_.goals_abandoned;
  }
  goal_.reset();
  follower_.reset();
}

bool Explorer::goal_frontier_remains() const {
  const OccupancyGrid& known = map_.known();
  const CellIndex g = known.world_to_cell_unchecked(goal_->translation());
  const int radius =
      static_cast<int>(std::ceil(options_.frontier.goal_search_radius_m / known.resolution())) + 1;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const CellIndex c{g.x + dx, g.y + dy};
      if (dx * dx + dy * dy <= radius * radius && known.in_bounds(c) &&
          is_frontier_cell(known, c)) {
        return true;
      }
    }
  }
  return false;
}

bool Explorer::is_blacklisted(const Eigen::Vector2d& p) const {
  return std::any_of(blacklist_.begin(), blacklist_.end(), [&](const Eigen::Vector2d& b) {
    return (b - p).norm() < options_.blacklist_radius_m;
  });
}

void Explorer::report_progress() {
  if (!callbacks_.on_progress) return;
  ExplorationProgress progress;
  progress.explored_m2 = map_.free_area_m2();
  progress.nodes = result_.nodes_inserted;
  progress.frontiers = frontiers_;
  progress.sim_time_s = clock_.now_s();
  progress.wall_s = std::chrono::duration<double>(WallClock::now() - wall_start_).count();
  callbacks_.on_progress(progress);
}

}  // namespace

ExplorationResult explore(const World& world, const Pose2& start, const Encoder& encoder,
                          const ExplorationOptions& options,
                          const ExplorationCallbacks& callbacks) {
  return Explorer(world, start, encoder, options, callbacks).run();
}

}  // namespace vlpg
