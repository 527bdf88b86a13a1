#include "core/planning/local/local_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/geometry/angle.h"
#include "core/planning/local/collision_probability.h"
#include "core/planning/local/local_planner_error.h"
#include "core/planning/local/mpepc_cost.h"
#include "core/planning/unicycle.h"

namespace vlpg {
namespace {

constexpr double kCycle = 0.1;  // Control period of the simulated loop, s.

// A 'w' x 'h' metre room, 0.05 m cells, walled on its border, origin at (0, 0).
OccupancyGrid walled_room(double w, double h) {
  const int cols = static_cast<int>(std::lround(w / 0.05));
  const int rows = static_cast<int>(std::lround(h / 0.05));
  OccupancyGrid grid = OccupancyGrid::filled(cols, rows, 0.05, {}, OccupancyGrid::kFree);
  for (int x = 0; x < cols; ++x) {
    grid.set_value({x, 0}, OccupancyGrid::kOccupied);
    grid.set_value({x, rows - 1}, OccupancyGrid::kOccupied);
  }
  for (int y = 0; y < rows; ++y) {
    grid.set_value({0, y}, OccupancyGrid::kOccupied);
    grid.set_value({cols - 1, y}, OccupancyGrid::kOccupied);
  }
  return grid;
}

// Budgets bounded by evaluations only, so that the tests do not depend on the machine's load.
LocalPlannerOptions deterministic_options() {
  LocalPlannerOptions options;
  options.optimizer.time_budget_s = 10.0;
  return options;
}

// A term that records every trajectory the planner scores and charges 'weight_per_m' for each
// metre it goes left of y = 'y_ref_m' in the map frame (a stand-in for a colleague's term such
// as object centering).
class RecordingTerm : public ProgressTerm {
 public:
  RecordingTerm(double y_ref_m, double weight_per_m)
      : y_ref_m_(y_ref_m), weight_per_m_(weight_per_m) {}
  std::string_view name() const override { return "recording"; }
  double segment_cost(const Trajectory& trajectory, std::size_t begin,
                      std::size_t end) const override {
    if (begin == 0) seen.push_back(trajectory);
    return weight_per_m_ * (std::max(0.0, trajectory[end].pose.y - y_ref_m_) -
                            std::max(0.0, trajectory[begin].pose.y - y_ref_m_));
  }
  mutable std::vector<Trajectory> seen;

 private:
  double y_ref_m_;
  double weight_per_m_;
};

TEST(LocalPlannerTest, DrivesToAGoalPoseInAnEmptyRoom) {
  const OccupancyGrid grid = walled_room(6.0, 6.0);
  const DistanceField field(grid, {});
  LocalPlanner planner(deterministic_options());
  const Pose2 goal{4.5, 4.0, kPi / 2};
  const ProgressToGoal progress({goal}, {});
  UnicycleState state{{1.0, 1.0, 0.0}, 0.0, 0.0};
  double min_clearance = std::numeric_limits<double>::infinity();
  int cycles = 0;
  for (; cycles < 400; ++cycles) {
    if (distance(state.pose, goal) < 0.1 &&
        std::abs(angle_difference(state.pose.theta, goal.theta)) < 0.1) {
      break;
    }
    const LocalPlannerResult plan = planner.plan(state, field, progress);
    state = step_unicycle(state, plan.command, kCycle);
    min_clearance = std::min(min_clearance, field.interpolate(state.pose.translation()));
  }
  EXPECT_LT(cycles, 400);
  EXPECT_LT(distance(state.pose, goal), 0.15);
  EXPECT_LT(std::abs(angle_difference(state.pose.theta, goal.theta)), deg_to_rad(10.0));
  EXPECT_GT(min_clearance, planner.options().limits.radius_m);
}

TEST(LocalPlannerTest, ReturnsTheBestTrajectoryActuallyEvaluated) {
  const OccupancyGrid grid = walled_room(6.0, 6.0);
  const DistanceField field(grid, {});
  const LocalPlannerOptions options = deterministic_options();
  LocalPlanner planner(options);
  // The goal lies ahead and to the left; the extra term makes the left expensive.
  const ProgressToGoal progress({{4.0, 4.0, 0.0}}, {});
  RecordingTerm recording(3.0, 3.0);
  const ProgressTerm* extra[] = {&recording};
  const UnicycleState state{{1.0, 3.0, 0.0}, 0.2, 0.0};
  const LocalPlannerResult plan = planner.plan(state, field, progress, extra);
  ASSERT_EQ(static_cast<int>(recording.seen.size()), plan.evaluations);
  // Rescore everything the planner evaluated; what it returned must be the minimum.
  const ProgressTerm* terms[] = {&progress, &recording};
  double best = std::numeric_limits<double>::infinity();
  const Trajectory* best_trajectory = nullptr;
  std::vector<Trajectory> seen = std::move(recording.seen);
  for (const Trajectory& t : seen) {
    std::vector<double> survival;
    segment_survival(t, field, options.limits.radius_m, options.collision, options.rollout.segments,
                     &survival);
    const double j = mpepc_cost(t, survival, terms, options.action, options.collision_cost).total;
    if (j < best) {
      best = j;
      best_trajectory = &t;
    }
  }
  ASSERT_NE(best_trajectory, nullptr);
  EXPECT_DOUBLE_EQ(plan.cost.total, best);
  ASSERT_EQ(plan.trajectory.size(), best_trajectory->size());
  for (std::size_t k = 0; k < plan.trajectory.size(); ++k) {
    EXPECT_EQ(plan.trajectory[k].pose, (*best_trajectory)[k].pose);
  }
  EXPECT_EQ(plan.command.v_mps, plan.trajectory.front().v_mps);
  const MpepcOptimizerOptions& o = options.optimizer;
  EXPECT_LE(plan.evaluations, 3 + o.global_max_evaluations + o.local_max_evaluations);
}

TEST(LocalPlannerTest, WarmStartsFromThePreviousSolution) {
  const OccupancyGrid grid = walled_room(6.0, 6.0);
  const DistanceField field(grid, {});
  LocalPlanner planner(deterministic_options());
  const ProgressToGoal progress({{4.0, 4.0, 0.0}}, {});
  const UnicycleState state{{1.0, 3.0, 0.0}, 0.2, 0.0};
  RecordingTerm recording(100.0, 0.0);  // Records only.
  const ProgressTerm* extra[] = {&recording};
  const LocalPlannerResult first = planner.plan(state, field, progress, extra);
  recording.seen.clear();
  const LocalPlannerResult second = planner.plan(state, field, progress, extra);
  // Seeds: the waypoint at full speed, a stop, then last cycle's target from the new pose.
  ASSERT_GE(recording.seen.size(), 3u);
  const Trajectory& warm = recording.seen[2];
  ASSERT_EQ(warm.size(), first.trajectory.size());
  for (std::size_t k = 0; k < warm.size(); ++k) {
    EXPECT_NEAR(warm[k].pose.x, first.trajectory[k].pose.x, 1e-9);
    EXPECT_NEAR(warm[k].pose.y, first.trajectory[k].pose.y, 1e-9);
  }
  EXPECT_LE(second.cost.total, first.cost.total + 1e-12);
}

TEST(LocalPlannerTest, ExtraProgressTermsShapeThePlan) {
  const OccupancyGrid grid = walled_room(6.0, 6.0);
  const DistanceField field(grid, {});
  const ProgressToGoal progress({{4.0, 4.0, 0.0}}, {});
  const UnicycleState state{{1.0, 3.0, 0.0}, 0.2, 0.0};
  LocalPlanner plain(deterministic_options());
  const LocalPlannerResult free_plan = plain.plan(state, field, progress);
  LocalPlanner penalized(deterministic_options());
  RecordingTerm left_is_expensive(3.0, 3.0);
  const ProgressTerm* extra[] = {&left_is_expensive};
  const LocalPlannerResult shaped = penalized.plan(state, field, progress, extra);
  // Without the term the plan heads for the goal (up and left); with it, it stays low.
  EXPECT_GT(free_plan.trajectory.back().pose.y, 3.3);
  EXPECT_LT(shaped.trajectory.back().pose.y, free_plan.trajectory.back().pose.y - 0.2);
}

// A term worth -1 per segment: its weight in J is exactly sum_i p_s_i.
class ConstantTerm : public ProgressTerm {
 public:
  std::string_view name() const override { return "constant"; }
  double segment_cost(const Trajectory&, std::size_t, std::size_t) const override { return -1.0; }
};

TEST(LocalPlannerTest, ProgressTermsAreWeightedBySurvival) {
  Trajectory t(41);
  for (int k = 0; k <= 40; ++k) t[static_cast<std::size_t>(k)].t_s = 0.1 * k;
  const ConstantTerm constant;
  const ProgressTerm* terms[] = {&constant, &constant};
  const std::vector<double> survival{1.0, 0.5, 0.25, 0.125};
  const MpepcCost cost = mpepc_cost(t, survival, terms, {}, 4.0);
  EXPECT_DOUBLE_EQ(cost.progress, -2.0 * (1.0 + 0.5 + 0.25 + 0.125));
  EXPECT_DOUBLE_EQ(cost.collision, 4.0 * (0.0 + 0.5 + 0.75 + 0.875));
  EXPECT_DOUBLE_EQ(cost.action, 0.0);
  EXPECT_DOUBLE_EQ(cost.survival, 0.125);
  EXPECT_DOUBLE_EQ(cost.total, cost.progress + cost.collision);
}

TEST(LocalPlannerTest, StaysInsideTheLimitsAndAvoidsAWallAhead) {
  // Facing a wall 0.9 m ahead at full speed with the goal behind it: the planner must turn or
  // brake, never touch it.
  OccupancyGrid grid = walled_room(6.0, 6.0);
  for (int y = 0; y < 120; ++y) grid.set_value({60, y}, OccupancyGrid::kOccupied);
  const DistanceField field(grid, {});
  LocalPlanner planner(deterministic_options());
  const ProgressToGoal progress({{5.0, 3.0, 0.0}}, {});
  UnicycleState state{{2.1, 3.0, 0.0}, 0.5, 0.0};
  const UnicycleLimits& limits = planner.options().limits;
  for (int k = 0; k < 100; ++k) {
    const LocalPlannerResult plan = planner.plan(state, field, progress);
    ASSERT_LE(std::abs(plan.command.v_mps - state.v_mps), limits.a_max_mps2 * kCycle + 1e-9);
    ASSERT_LE(std::abs(plan.command.w_radps - state.w_radps),
              limits.alpha_max_radps2 * kCycle + 1e-9);
    state = step_unicycle(state, plan.command, kCycle);
    ASSERT_GT(field.interpolate(state.pose.translation()), limits.radius_m) << "cycle " << k;
  }
}

TEST(LocalPlannerTest, RejectsBadOptionsAndStates) {
  LocalPlannerOptions options;
  options.optimizer.local_algorithm = nlopt::LD_MMA;
  try {
    LocalPlanner planner(options);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("local_algorithm"), std::string::npos) << e.what();
  }
  options = {};
  options.collision_cost = -1.0;
  EXPECT_THROW(LocalPlanner{options}, std::invalid_argument);
  const OccupancyGrid grid = walled_room(2.0, 2.0);
  const DistanceField field(grid, {});
  LocalPlanner planner(LocalPlannerOptions{});
  const ProgressToGoal progress({{1.0, 1.0, 0.0}}, {});
  EXPECT_THROW(planner.plan({{std::nan(""), 1.0, 0.0}, 0.0, 0.0}, field, progress), StateNotFinite);
}

}  // namespace
}  // namespace vlpg
