#ifndef VLPG_TESTS_CORE_SIM_CLOSET_ROOM_H_
#define VLPG_TESTS_CORE_SIM_CLOSET_ROOM_H_

#include <string>
#include <utility>
#include <vector>

#include "core/sim/world_rasterizer.h"

namespace vlpg::testing {

// A 'side' x 'side' upright box named "<category>_1" centred at (x, y), yaw 0.
inline ObjectBox square_box(const std::string& category, double x, double y, double side,
                            double z_min, double z_max) {
  ObjectBox b;
  b.name = category + "_1";
  b.category = category;
  b.pose = {x, y, 0.0};
  b.width_m = side;
  b.depth_m = side;
  b.z_min = z_min;
  b.z_max = z_max;
  return b;
}

// 'objects' in a 6 x 4 m walled room whose north-east corner (x > 5, y > 3) is a closed closet.
inline World closet_room(std::vector<ObjectBox> objects) {
  WorldGeometry g;
  g.name = "closet_room";
  g.walls = {{{0, 0}, {6, 0}, 0.2, 2.5}, {{6, 0}, {6, 4}, 0.2, 2.5}, {{6, 4}, {0, 4}, 0.2, 2.5},
             {{0, 4}, {0, 0}, 0.2, 2.5}, {{5, 4}, {5, 3}, 0.1, 2.5}, {{5, 3}, {6, 3}, 0.1, 2.5}};
  g.objects = std::move(objects);
  return rasterize_world(g, {});
}

}  // namespace vlpg::testing

#endif  // VLPG_TESTS_CORE_SIM_CLOSET_ROOM_H_
