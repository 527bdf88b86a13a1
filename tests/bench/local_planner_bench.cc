// One MPEPC local-planner cycle (global + local NLopt stages and their rollouts) on the AWS
// small house, in a closed loop so that the warm start is exercised as in service.
// Counters: median and p95 cycle time, rollouts per cycle and rollouts per second.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "core/map/distance_field.h"
#include "core/map/map_io.h"
#include "core/planning/local/local_planner.h"
#include "core/planning/local/mpepc_objective.h"
#include "core/planning/local/progress_to_goal.h"
#include "core/planning/unicycle.h"

namespace vlpg {
namespace {

constexpr double kCycle = 0.1;  // Control period, s.

const DistanceField& house_field() {
  // Built once per process for the benchmark only (not part of core).
  static const DistanceField field(
      load_map_server_yaml(std::string(VLPG_SHARED_DIR) + "/worlds/aws_small_house/map.yaml"), {});
  return field;
}

const std::vector<Pose2> kRoute{{3.5, -3.5, 0.0}, {6.0, -3.25, 0.0}, {6.5, -1.0, 1.5708}};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void BM_LocalPlannerCycle(benchmark::State& state) {
  const DistanceField field = house_field();
  LocalPlanner planner(LocalPlannerOptions{});
  ProgressToGoal progress(kRoute, {});
  progress.set_active(1);
  UnicycleState robot{kRoute.front(), 0.0, 0.0};
  std::vector<double> cycle_s;
  double evaluations = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const LocalPlannerResult plan = planner.plan(robot, field, progress);
    cycle_s.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    evaluations += plan.evaluations;
    robot = step_unicycle(robot, plan.command, kCycle);
    if (distance(robot.pose, kRoute[1]) < 0.5) progress.set_active(2);
    if (distance(robot.pose, kRoute.back()) < 0.15) {
      robot = {kRoute.front(), 0.0, 0.0};
      progress.set_active(1);
      planner.reset();
    }
  }
  double total = 0.0;
  for (const double s : cycle_s) total += s;
  state.counters["median_ms"] = 1e3 * percentile(cycle_s, 0.5);
  state.counters["p95_ms"] = 1e3 * percentile(cycle_s, 0.95);
  state.counters["rollouts_per_cycle"] = evaluations / static_cast<double>(cycle_s.size());
  state.counters["rollouts_per_s"] = evaluations / total;
}
BENCHMARK(BM_LocalPlannerCycle)->Unit(benchmark::kMillisecond);

// One candidate alone: rollout, survival from the distance field, expected cost.
void BM_RolloutAndScore(benchmark::State& state) {
  const DistanceField field = house_field();
  const LocalPlannerOptions options;
  ProgressToGoal progress(kRoute, {});
  progress.set_active(1);
  const ProgressTerm* terms[] = {&progress};
  const UnicycleState robot{kRoute.front(), 0.3, 0.0};
  MpepcObjective objective(robot, field, terms, options);
  double r = 0.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(objective.evaluate({r, 0.3, -0.2, 0.5}));
    r = r > 2.5 ? 0.5 : r + 0.01;
  }
  state.counters["rollouts_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RolloutAndScore);

}  // namespace
}  // namespace vlpg

BENCHMARK_MAIN();
