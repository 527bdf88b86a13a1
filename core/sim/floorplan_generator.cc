#include "core/sim/floorplan_generator.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/sim/floorplan_furnisher.h"
#include "core/sim/floorplan_layout.h"
#include "core/sim/floorplan_random.h"
#include "core/sim/reachable_cells.h"
#include "core/sim/world_rasterizer.h"

namespace vlpg {
namespace {

// The first room of 'plan' none of whose interior cells is reachable from the start.
std::optional<int> unreachable_room(const Floorplan& plan, double radius_m) {
  const World world = rasterize_world(plan.geometry, {});
  const std::vector<std::uint8_t> reached = reachable_cells(world.map, plan.start, radius_m);
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const Rect& in = plan.rooms[r].interior;
    const std::vector<Eigen::Vector2d> corners = {
        in.min, {in.max.x(), in.min.y()}, in.max, {in.min.x(), in.max.y()}};
    bool any = false;
    for (const CellIndex c : polygon_cells(world.map, corners)) {
      any = any || reached[static_cast<std::size_t>(world.map.linear_index(c))];
    }
    if (!any) return static_cast<int>(r);
  }
  return std::nullopt;
}

// Takes out the last-placed group of 'room' (any room when it is < 0) that stands on the
// floor; false when none is left.
bool remove_last_floor_group(Floorplan& plan, std::vector<int>& groups, int room) {
  std::optional<int> last;
  for (std::size_t i = 0; i < plan.geometry.objects.size(); ++i) {
    if ((room < 0 || plan.room_of_object[i] == room) && plan.geometry.objects[i].z_min < 0.3) {
      last = groups[i];
    }
  }
  if (!last) return false;
  std::vector<ObjectBox> objects;
  std::vector<int> rooms;
  std::vector<int> kept_groups;
  for (std::size_t i = 0; i < plan.geometry.objects.size(); ++i) {
    if (groups[i] == *last) continue;
    objects.push_back(plan.geometry.objects[i]);
    rooms.push_back(plan.room_of_object[i]);
    kept_groups.push_back(groups[i]);
  }
  plan.geometry.objects = std::move(objects);
  plan.room_of_object = std::move(rooms);
  groups = std::move(kept_groups);
  return true;
}

}  // namespace

Floorplan generate_floorplan(std::uint64_t seed, const std::string& name,
                             const FloorplanOptions& options) {
  options.validate();
  FloorplanRandom random(seed);
  Floorplan plan = layout_floorplan(options, random);
  plan.geometry.name = name;
  std::vector<int> groups = furnish_floorplan(plan, options, random);
  while (const std::optional<int> room = unreachable_room(plan, options.robot_radius_m)) {
    // What blocks the way may stand elsewhere (in the corridor): then the last piece anywhere.
    if (!remove_last_floor_group(plan, groups, *room) &&
        !remove_last_floor_group(plan, groups, -1)) {
      throw std::logic_error("generate_floorplan: seed " + std::to_string(seed) + ": room " +
                             plan.rooms[static_cast<std::size_t>(*room)].name +
                             " is unreachable without furniture");
    }
  }
  return plan;
}

}  // namespace vlpg
