#include "core/eval/scenario.h"

#include <cmath>
#include <random>
#include <vector>

#include "core/eval/ground_truth.h"
#include "core/geometry/angle.h"
#include "core/options/option_checks.h"
#include "core/planning/costmap.h"
#include "core/planning/global/planner_error.h"
#include "core/planning/global/theta_star.h"
#include "core/sim/world_rasterizer.h"

namespace vlpg {
namespace {

// Whether every map cell under 'footprint' is free in 'map' or lies under 'old_footprint'.
bool lands_on_floor(const OccupancyGrid& map, const std::vector<Eigen::Vector2d>& footprint,
                    const std::vector<Eigen::Vector2d>& old_footprint) {
  const std::vector<CellIndex> cells = polygon_cells(map, footprint);
  if (cells.empty()) return false;
  std::vector<std::uint8_t> old(static_cast<std::size_t>(map.width()) * map.height(), 0);
  for (const CellIndex& c : polygon_cells(map, old_footprint)) {
    old[static_cast<std::size_t>(map.linear_index(c))] = 1;
  }
  for (const CellIndex& c : cells) {
    if (map.value(c) != OccupancyGrid::kFree &&
        !old[static_cast<std::size_t>(map.linear_index(c))]) {
      return false;
    }
  }
  return true;
}

Scenario occluded(const World& world, std::size_t target, const Pose2& viewpoint,
                  const ScenarioOptions& options) {
  const Eigen::Vector2d centre = object_center(world.objects[target]);
  const double d = (centre - viewpoint.translation()).norm();
  const double at = std::max(options.occluder.depth_m, options.occluder_fraction * d);
  if (at >= d - 0.5 * options.occluder.depth_m) {
    throw ScenarioError("the viewpoint is " + std::to_string(d) + " m from the object: too close " +
                        "to put an occluder between them");
  }
  Scenario s{place_occluder(world, viewpoint, centre, at, options.occluder), {}, {}, 0, 0, 0, ""};
  s.note = "occluder " + std::to_string(at) + " m in front of the initial viewpoint";
  return s;
}

Scenario displaced(const World& world, std::size_t target, const Pose2& start,
                   double robot_radius_m, const ScenarioOptions& options, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> length(options.displace_min_m, options.displace_max_m);
  const WorldObject& object = world.objects[target];
  for (int i = 0; i < options.max_tries; ++i) {
    const double a = angle(rng);
    const Eigen::Vector2d offset = length(rng) * Eigen::Vector2d(std::cos(a), std::sin(a));
    std::vector<Eigen::Vector2d> moved = object.footprint;
    for (Eigen::Vector2d& p : moved) p += offset;
    if (!lands_on_floor(world.map, moved, object.footprint)) continue;
    try {
      Scenario s{displace_object(world, target, offset), {}, {}, 0, 0, 0, ""};
      if (!is_free_pose(s.world.map, start, robot_radius_m)) continue;  // Not onto the robot.
      s.note = object.name + " moved by " + std::to_string(offset.norm()) + " m";
      return s;
    } catch (const std::invalid_argument&) {
      continue;
    }
  }
  throw ScenarioError("no free place to displace " + object.name + " to");
}

bool reachable(const Costmap& costmap, const Pose2& from, const Pose2& to) {
  try {
    plan_theta_star(costmap, from, to, {});
    return true;
  } catch (const PlannerError&) {
    return false;
  }
}

Pose2 random_start(const World& world, const Pose2& nominal_start, const ScenarioOptions& options,
                   double robot_radius_m, std::mt19937_64& rng) {
  CostmapOptions costmap_options;
  costmap_options.robot_radius_m = robot_radius_m;
  const Costmap costmap(world.map, costmap_options);
  const Eigen::Vector2d lo = world.map.cell_center({0, 0});
  const Eigen::Vector2d hi = world.map.cell_center({world.map.width() - 1, world.map.height() - 1});
  std::uniform_real_distribution<double> x(lo.x(), hi.x());
  std::uniform_real_distribution<double> y(lo.y(), hi.y());
  std::uniform_real_distribution<double> theta(-kPi, kPi);
  for (int i = 0; i < options.max_tries; ++i) {
    const Pose2 p{x(rng), y(rng), theta(rng)};
    if (is_free_pose(world.map, p, options.clearance_m) && reachable(costmap, nominal_start, p)) {
      return p;
    }
  }
  throw ScenarioError("no reachable free start found");
}

}  // namespace

std::string_view to_string(Perturbation perturbation) {
  switch (perturbation) {
    case Perturbation::kNominal:
      return "nominal";
    case Perturbation::kOccluded:
      return "occluded";
    case Perturbation::kDisplaced:
      return "displaced";
    case Perturbation::kLocalizationNoise:
      return "localization_noise";
    case Perturbation::kRandomStart:
      return "random_start";
  }
  return "unknown";
}

std::optional<Perturbation> parse_perturbation(std::string_view name) {
  for (Perturbation p : {Perturbation::kNominal, Perturbation::kOccluded, Perturbation::kDisplaced,
                         Perturbation::kLocalizationNoise, Perturbation::kRandomStart}) {
    if (to_string(p) == name) return p;
  }
  return std::nullopt;
}

void ScenarioOptions::validate() const {
  const OptionChecks checks("ScenarioOptions");
  occluder.validate();
  checks.require(occluder_fraction > 0.0 && occluder_fraction < 1.0, "occluder_fraction",
                 occluder_fraction, "in (0, 1)");
  checks.non_negative(displace_min_m, "displace_min_m");
  checks.require(displace_max_m >= displace_min_m && std::isfinite(displace_max_m),
                 "displace_max_m", displace_max_m, ">= displace_min_m");
  for (const auto& [value, name] : {std::pair{start_sigma_xy_m, "start_sigma_xy_m"},
                                    std::pair{start_sigma_theta_rad, "start_sigma_theta_rad"},
                                    std::pair{odometry_relative_sigma, "odometry_relative_sigma"},
                                    std::pair{odometry_xy_sigma_m, "odometry_xy_sigma_m"},
                                    std::pair{odometry_theta_sigma_rad, "odometry_theta_sigma_rad"},
                                    std::pair{clearance_m, "clearance_m"}}) {
    checks.require(std::isfinite(value) && value >= 0.0, name, value, ">= 0");
  }
  checks.require(max_tries >= 1, "max_tries", max_tries, ">= 1");
}

Scenario make_scenario(const World& world, Perturbation perturbation, std::size_t target,
                       const Pose2& viewpoint, const Pose2& nominal_start, std::uint64_t seed,
                       const ScenarioOptions& options, double robot_radius_m) {
  options.validate();
  std::mt19937_64 rng(seed);
  Scenario s{world, nominal_start, {}, 0, 0, 0, "nominal"};
  switch (perturbation) {
    case Perturbation::kNominal:
      break;
    case Perturbation::kOccluded:
      s = occluded(world, target, viewpoint, options);
      break;
    case Perturbation::kDisplaced:
      s = displaced(world, target, nominal_start, robot_radius_m, options, rng);
      break;
    case Perturbation::kLocalizationNoise: {
      const LocalizationNoise noise{options.start_sigma_xy_m, options.start_sigma_theta_rad, seed};
      // The robot believes it is at 'noisy' and keeps that bias (SimulatedRobotOptions).
      const Pose2 noisy = add_localization_noise(nominal_start, noise);
      s.estimate_offset = {noisy.x - nominal_start.x, noisy.y - nominal_start.y,
                           angle_difference(nominal_start.theta, noisy.theta)};
      s.odometry_relative_sigma = options.odometry_relative_sigma;
      s.odometry_xy_sigma_m = options.odometry_xy_sigma_m;
      s.odometry_theta_sigma_rad = options.odometry_theta_sigma_rad;
      s.note = "start estimate off by " + std::to_string(distance(noisy, nominal_start)) + " m";
      break;
    }
    case Perturbation::kRandomStart:
      s.start = random_start(world, nominal_start, options, robot_radius_m, rng);
      s.note = "random start";
      break;
  }
  if (perturbation != Perturbation::kRandomStart) s.start = nominal_start;
  if (!is_free_pose(s.world.map, s.start, robot_radius_m)) {
    throw ScenarioError("the start pose collides with the perturbed world");
  }
  return s;
}

}  // namespace vlpg
