#include "core/sim/floorplan_layout.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "core/geometry/angle.h"

namespace vlpg {
namespace {

// The room kinds drawn for rooms beyond the living room, the kitchen and the bathroom.
const char* const kOtherKinds[] = {"bedroom", "bedroom", "kids room", "office", "storage room"};

// Clearance between a door and the corner of its wall, metres: room for the jamb.
constexpr double kJamb = 0.3;
// Wall pieces shorter than this are left out (they arise where an opening meets a corner).
constexpr double kMinSegment = 0.01;

struct Band {
  double y0, y1;        // Between the wall centre lines.
  bool corridor_above;  // The corridor is at y1 (else at y0).
};

// Splits [0, width] into rooms of at least options.min_room_width_m.
std::vector<double> room_cuts(double width, const FloorplanOptions& options,
                              FloorplanRandom& random) {
  int rooms = std::max(1, static_cast<int>(std::lround(width / options.mean_room_width_m)));
  while (rooms > 1 && width / rooms < options.min_room_width_m + 0.4) --rooms;
  std::vector<double> cuts = {0.0};
  for (int i = 1; i < rooms; ++i) cuts.push_back(width * i / rooms + random.uniform(-0.4, 0.4));
  cuts.push_back(width);
  return cuts;
}

// A wall from 'from' to 'to' with door gaps of the given centres (along the wall) and widths.
void add_wall(WorldGeometry& g, Eigen::Vector2d from, Eigen::Vector2d to, double thickness,
              std::vector<std::pair<double, double>> gaps) {
  const Eigen::Vector2d dir = (to - from).normalized();
  std::sort(gaps.begin(), gaps.end());
  double at = 0.0;
  const double length = (to - from).norm();
  for (const auto& [centre, width] : gaps) {
    const double gap_from = centre - 0.5 * width;
    if (gap_from > at + kMinSegment)
      g.walls.push_back({from + at * dir, from + gap_from * dir, thickness, 2.5});
    at = centre + 0.5 * width;
  }
  if (length > at + kMinSegment) g.walls.push_back({from + at * dir, to, thickness, 2.5});
}

// Names and kinds for 'rooms' (the corridor excluded), by area.
void assign_kinds(std::vector<FloorplanRoom>& rooms, FloorplanRandom& random) {
  std::vector<std::size_t> order(rooms.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return rooms[a].walls.size().prod() > rooms[b].walls.size().prod();
  });
  std::map<std::string, int> count;
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    std::string kind;
    if (rank == 0) {
      kind = "living room";
    } else if (rank == 1) {
      kind = "kitchen";
    } else if (rank + 1 == order.size() && order.size() >= 4) {
      kind = "bathroom";
    } else {
      kind = kOtherKinds[random.integer(0, std::size(kOtherKinds) - 1)];
    }
    const int n = ++count[kind];
    rooms[order[rank]].kind = kind;
    rooms[order[rank]].name = n == 1 ? kind : kind + " " + std::to_string(n);
  }
}

Eigen::Vector2d swapped(const Eigen::Vector2d& p) { return {p.y(), p.x()}; }

// Mirrors the plan about the diagonal x = y, so that the corridor runs along y.
void transpose(Floorplan& plan) {
  for (WallSegment& w : plan.geometry.walls) {
    w.from = swapped(w.from);
    w.to = swapped(w.to);
  }
  for (FloorplanRoom& r : plan.rooms) {
    r.walls = {swapped(r.walls.min), swapped(r.walls.max)};
    r.interior = {swapped(r.interior.min), swapped(r.interior.max)};
  }
  for (FloorplanDoor& d : plan.doors) {
    d.centre = swapped(d.centre);
    d.wall_along_x = !d.wall_along_x;
  }
  plan.start = {plan.start.y, plan.start.x, wrap_angle(kPi / 2.0 - plan.start.theta)};
}

Rect interior_of(const Rect& walls, double half_wall) {
  return {walls.min.array() + half_wall, walls.max.array() - half_wall};
}

}  // namespace

Floorplan layout_floorplan(const FloorplanOptions& o, FloorplanRandom& random) {
  const double width = random.uniform(o.min_house_width_m, o.max_house_width_m);
  const double corridor = random.uniform(o.min_corridor_m, o.max_corridor_m);
  const double south = random.uniform(o.min_room_depth_m, o.max_room_depth_m);
  const double north = random.uniform(o.min_room_depth_m, o.max_room_depth_m);
  const double depth = south + corridor + north;
  Floorplan plan;
  WorldGeometry& g = plan.geometry;
  const double outer = o.outer_wall_m;
  const double inner = o.inner_wall_m;
  add_wall(g, {0, 0}, {width, 0}, outer, {});
  add_wall(g, {width, 0}, {width, depth}, outer, {});
  add_wall(g, {width, depth}, {0, depth}, outer, {});
  add_wall(g, {0, depth}, {0, 0}, outer, {});
  const double half = 0.5 * inner;
  const Rect hall{{0.0, south}, {width, south + corridor}};
  for (const Band band : {Band{0.0, south, true}, Band{south + corridor, depth, false}}) {
    const std::vector<double> cuts = room_cuts(width, o, random);
    const double corridor_y = band.corridor_above ? band.y1 : band.y0;
    std::vector<std::pair<double, double>> corridor_gaps;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double x0 = cuts[i];
      const double x1 = cuts[i + 1];
      FloorplanRoom room;
      room.walls = {{x0, band.y0}, {x1, band.y1}};
      room.interior = interior_of(room.walls, half);
      // Outer walls are thicker than inner ones on the rooms' outer sides.
      if (x0 == 0.0) room.interior.min.x() = 0.5 * outer;
      if (x1 == width) room.interior.max.x() = width - 0.5 * outer;
      if (band.y0 == 0.0) room.interior.min.y() = 0.5 * outer;
      if (band.y1 == depth) room.interior.max.y() = depth - 0.5 * outer;
      plan.rooms.push_back(room);
      if (random.chance(o.open_plan_probability)) {
        // No wall to the corridor: the opening is a door as wide as the room.
        corridor_gaps.push_back({0.5 * (x0 + x1), x1 - x0});
        plan.doors.push_back({{0.5 * (x0 + x1), corridor_y}, true, x1 - x0 - 2.0 * kJamb});
        continue;
      }
      const double door = random.uniform(o.min_door_m, o.max_door_m);
      const double lo = x0 + kJamb + 0.5 * door;
      const double hi = x1 - kJamb - 0.5 * door;
      const double at = lo < hi ? random.uniform(lo, hi) : 0.5 * (x0 + x1);
      corridor_gaps.push_back({at, door});
      plan.doors.push_back({{at, corridor_y}, true, door});
    }
    add_wall(g, {0.0, corridor_y}, {width, corridor_y}, inner, corridor_gaps);
    for (std::size_t i = 1; i + 1 < cuts.size(); ++i) {
      std::vector<std::pair<double, double>> gaps;
      const double door = random.uniform(o.min_door_m, o.max_door_m);
      if (random.chance(o.side_door_probability) && band.y1 - band.y0 > door + 2 * kJamb + 0.2) {
        const double at =
            random.uniform(band.y0 + kJamb + 0.5 * door, band.y1 - kJamb - 0.5 * door);
        gaps.push_back({at - band.y0, door});
        plan.doors.push_back({{cuts[i], at}, false, door});
      }
      add_wall(g, {cuts[i], band.y0}, {cuts[i], band.y1}, inner, gaps);
    }
  }
  assign_kinds(plan.rooms, random);
  FloorplanRoom hallway{"hallway", "hallway", hall, interior_of(hall, half)};
  hallway.interior.min.x() = 0.5 * outer;
  hallway.interior.max.x() = width - 0.5 * outer;
  plan.rooms.push_back(hallway);
  plan.start = {0.5 * width, south + 0.5 * corridor, 0.0};
  if (random.chance(0.5)) transpose(plan);
  return plan;
}

}  // namespace vlpg
