#include "core/sim/perturbation.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "core/options/option_checks.h"
#include "core/sim/world_rasterizer.h"

namespace vlpg {
namespace {

std::string pose_string(const Pose2& p) {
  return "(" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.theta) +
         ")";
}

// Whether object 'o' keeps its footprint cells occupied when another object leaves them.
bool holds_cells(const WorldObject& o, const WorldRasterOptions& options) {
  return occupies_floor(o, options) && (!o.structural || o.category == "wall");
}

void check_movable(const World& world, std::size_t index) {
  if (index >= world.objects.size()) {
    throw std::out_of_range("object index " + std::to_string(index) + " is not below " +
                            std::to_string(world.objects.size()));
  }
  if (world.objects[index].structural) {
    throw std::invalid_argument("object " + world.objects[index].name + " is structural");
  }
}

void check_inside(const OccupancyGrid& map, const WorldObject& o) {
  for (const Eigen::Vector2d& p : o.footprint) {
    if (!map.world_to_cell(p)) {
      throw std::invalid_argument("object " + o.name + " corner (" + std::to_string(p.x()) + ", " +
                                  std::to_string(p.y()) + ") lies outside the map");
    }
  }
}

// Frees the cells of object 'index' that no other cell-holding object covers.
void free_cells(World& world, std::size_t index, const WorldRasterOptions& options) {
  const WorldObject& gone = world.objects[index];
  if (!occupies_floor(gone, options)) return;
  std::vector<std::int8_t> held(world.map.data().size(), 0);
  for (std::size_t k = 0; k < world.objects.size(); ++k) {
    if (k == index || !holds_cells(world.objects[k], options)) continue;
    for (const CellIndex c : polygon_cells(world.map, world.objects[k].footprint)) {
      held[static_cast<std::size_t>(world.map.linear_index(c))] = 1;
    }
  }
  for (const CellIndex c : polygon_cells(world.map, gone.footprint)) {
    if (!held[static_cast<std::size_t>(world.map.linear_index(c))]) {
      world.map.set_value(c, OccupancyGrid::kFree);
    }
  }
}

void occupy_cells(World& world, const WorldObject& o, const WorldRasterOptions& options) {
  if (!occupies_floor(o, options)) return;
  for (const CellIndex c : polygon_cells(world.map, o.footprint)) {
    world.map.set_value(c, OccupancyGrid::kOccupied);
  }
}

// Uniform in (0, 1], from the top 53 bits of a standard-specified engine.
double uniform(std::mt19937_64& engine) {
  return (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53;
}

// A standard normal by Box-Muller (std::normal_distribution differs between libraries).
double standard_normal(std::mt19937_64& engine) {
  const double r = std::sqrt(-2.0 * std::log(uniform(engine)));
  return r * std::cos(2.0 * kPi * uniform(engine));
}

}  // namespace

void OccluderOptions::validate() const {
  const OptionChecks checks("OccluderOptions");
  checks.require(width_m > 0.0, "width_m", width_m, "> 0");
  checks.require(depth_m > 0.0, "depth_m", depth_m, "> 0");
  checks.require(height_m > 0.0, "height_m", height_m, "> 0");
}

void LocalizationNoise::validate() const {
  const OptionChecks checks("LocalizationNoise");
  checks.non_negative(sigma_xy_m, "sigma_xy_m");
  checks.non_negative(sigma_theta_rad, "sigma_theta_rad");
}

World place_occluder(World world, const Pose2& viewpoint, const Eigen::Vector2d& target,
                     double distance_from_viewpoint_m, const OccluderOptions& options) {
  options.validate();
  const Eigen::Vector2d line = target - viewpoint.translation();
  if (!(distance_from_viewpoint_m > 0.0) || !(distance_from_viewpoint_m < line.norm())) {
    throw std::invalid_argument("occluder distance " + std::to_string(distance_from_viewpoint_m) +
                                " m must lie in (0, " + std::to_string(line.norm()) + ") m");
  }
  const Eigen::Vector2d centre =
      viewpoint.translation() + line.normalized() * distance_from_viewpoint_m;
  int count = 1;
  for (const WorldObject& o : world.objects) count += o.name.starts_with("occluder_") ? 1 : 0;
  WorldObject box;
  box.name = "occluder_" + std::to_string(count);
  box.category = "box";
  box.aliases = {"carton", "cardboard box"};
  // Width across the line of sight: the box's heading is perpendicular to it.
  box.pose = {centre.x(), centre.y(), wrap_angle(std::atan2(line.y(), line.x()) + kPi / 2.0)};
  box.footprint = box_footprint(box.pose, options.width_m, options.depth_m);
  box.z_min = 0.0;
  box.z_max = options.height_m;
  check_inside(world.map, box);
  occupy_cells(world, box, {});
  world.objects.push_back(std::move(box));
  return world;
}

World displace_object(World world, std::size_t index, const Eigen::Vector2d& offset,
                      const WorldRasterOptions& options) {
  options.validate();
  check_movable(world, index);
  WorldObject moved = world.objects[index];
  moved.pose.x += offset.x();
  moved.pose.y += offset.y();
  for (Eigen::Vector2d& p : moved.footprint) p += offset;
  check_inside(world.map, moved);
  free_cells(world, index, options);
  occupy_cells(world, moved, options);
  world.objects[index] = std::move(moved);
  return world;
}

World remove_object(World world, std::size_t index, const WorldRasterOptions& options) {
  options.validate();
  check_movable(world, index);
  free_cells(world, index, options);
  world.objects.erase(world.objects.begin() + static_cast<std::ptrdiff_t>(index));
  return world;
}

Pose2 add_localization_noise(const Pose2& truth, const LocalizationNoise& noise,
                             std::uint64_t draw_index) {
  noise.validate();
  std::seed_seq seq{
      static_cast<std::uint32_t>(noise.seed), static_cast<std::uint32_t>(noise.seed >> 32),
      static_cast<std::uint32_t>(draw_index), static_cast<std::uint32_t>(draw_index >> 32)};
  std::mt19937_64 engine(seq);
  const double ex = noise.sigma_xy_m * standard_normal(engine);
  const double ey = noise.sigma_xy_m * standard_normal(engine);
  const double et = noise.sigma_theta_rad * standard_normal(engine);
  return {truth.x + ex, truth.y + ey, wrap_angle(truth.theta + et)};
}

bool is_free_pose(const OccupancyGrid& map, const Pose2& pose, double clearance_m) {
  if (!pose.is_finite()) return false;
  const auto centre = map.world_to_cell(pose.translation());
  if (!centre) return false;
  const int r = static_cast<int>(std::ceil(clearance_m / map.resolution()));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const CellIndex c{centre->x + dx, centre->y + dy};
      if ((map.cell_center(c) - pose.translation()).norm() > clearance_m && (dx != 0 || dy != 0)) {
        continue;
      }
      if (!map.in_bounds(c) || !map.is_free(c)) return false;
    }
  }
  return true;
}

void validate_start_pose(const OccupancyGrid& map, const Pose2& start, double clearance_m) {
  if (!is_free_pose(map, start, clearance_m)) {
    throw std::invalid_argument("start pose " + pose_string(start) + " is not free with " +
                                std::to_string(clearance_m) + " m clearance");
  }
}

}  // namespace vlpg
