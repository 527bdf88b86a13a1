// Theta* against 8-connected A* on the AWS small house (500 x 500 cells at 5 cm): 50 fixed,
// seeded start/goal pairs in free space (clearance >= the robot radius), more than 3 m apart and
// joined by a path. Each iteration plans all 50 with a reused planner; the counters report the
// per-query median and p95 thread CPU time over all iterations (robust on a loaded machine; the
// wall-time median too), mean expansions and, for Theta*, the
// path length ratio Theta*/A* (mean and max). The benchmark argument is cost_weight * 100.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <random>
#include <utility>
#include <vector>

#include "core/geometry/angle.h"
#include "core/map/map_io.h"
#include "core/planning/global/a_star.h"
#include "core/planning/global/planner_error.h"
#include "core/planning/global/theta_star.h"

#ifndef VLPG_SHARED_DIR
#define VLPG_SHARED_DIR "../shared"
#endif

namespace vlpg {
namespace {

constexpr int kQueryCount = 50;
constexpr double kMinSeparationM = 3.0;
constexpr std::uint32_t kSeed = 20240607;

using Query = std::pair<Pose2, Pose2>;

const Costmap& house_costmap() {
  static const Costmap costmap(load_map_server_yaml(std::filesystem::path(VLPG_SHARED_DIR) /
                                                    "worlds/aws_small_house/map.yaml"),
                               CostmapOptions{});
  return costmap;
}

// 'kQueryCount' feasible, far-apart pairs of non-lethal cell centres with random headings.
std::vector<Query> house_queries(const Costmap& costmap) {
  std::mt19937 rng(kSeed);
  std::uniform_int_distribution<int> x(0, costmap.width() - 1);
  std::uniform_int_distribution<int> y(0, costmap.height() - 1);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  const auto random_pose = [&] {
    while (true) {
      const CellIndex c{x(rng), y(rng)};
      if (costmap.is_lethal(c)) continue;
      const Eigen::Vector2d p = costmap.cell_center(c);
      return Pose2{p.x(), p.y(), heading(rng)};
    }
  };
  AStar reachability(costmap, GridSearchOptions{});
  std::vector<Query> queries;
  while (queries.size() < kQueryCount) {
    const Pose2 start = random_pose();
    const Pose2 goal = random_pose();
    if (distance(start, goal) <= kMinSeparationM) continue;
    try {
      reachability.plan(start, goal);
      queries.emplace_back(start, goal);
    } catch (const NoPathFound&) {
    }
  }
  return queries;
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  return values[rank];
}

GridSearchOptions options_of(const benchmark::State& state) {
  GridSearchOptions options;
  options.cost_weight = static_cast<double>(state.range(0)) / 100.0;
  return options;
}

template <typename Planner>
void run_house_queries(benchmark::State& state, bool compare_with_a_star) {
  const Costmap& costmap = house_costmap();
  const std::vector<Query> queries = house_queries(costmap);
  const GridSearchOptions options = options_of(state);
  Planner planner(costmap, options);
  std::vector<double> a_star_length_m;
  if (compare_with_a_star) {
    AStar a_star(costmap, options);
    for (const auto& [start, goal] : queries) {
      a_star_length_m.push_back(a_star.plan(start, goal).length_m());
    }
  }
  std::vector<double> times_ms;
  std::vector<double> wall_ms;
  std::vector<double> ratios;
  double expansions = 0.0;
  for (auto _ : state) {
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const auto begin = std::chrono::steady_clock::now();
      const double cpu_begin = thread_cpu_ms();
      const Path path = planner.plan(queries[q].first, queries[q].second);
      times_ms.push_back(thread_cpu_ms() - cpu_begin);
      const auto end = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(path.waypoints.data());
      wall_ms.push_back(std::chrono::duration<double, std::milli>(end - begin).count());
      expansions += static_cast<double>(path.expansions);
      if (compare_with_a_star) ratios.push_back(path.length_m() / a_star_length_m[q]);
    }
  }
  state.counters["median_ms"] = percentile(times_ms, 0.5);
  state.counters["p95_ms"] = percentile(times_ms, 0.95);
  state.counters["median_wall_ms"] = percentile(wall_ms, 0.5);
  state.counters["expansions"] = expansions / static_cast<double>(times_ms.size());
  if (compare_with_a_star) {
    double sum = 0.0;
    for (const double r : ratios) sum += r;
    state.counters["len_ratio_mean"] = sum / static_cast<double>(ratios.size());
    state.counters["len_ratio_max"] = *std::max_element(ratios.begin(), ratios.end());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(times_ms.size()));
}

void BM_ThetaStarHouse(benchmark::State& state) { run_house_queries<ThetaStar>(state, true); }
void BM_AStarHouse(benchmark::State& state) { run_house_queries<AStar>(state, false); }

BENCHMARK(BM_ThetaStarHouse)->Arg(0)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AStarHouse)->Arg(0)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vlpg

BENCHMARK_MAIN();
